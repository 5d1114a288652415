# satyrr_monitor: the pure core (snapshot JSON, SSE framing) as unit tests; the read-only
# participant and the page in a real browser as loopback tests.
satyrr_add_gtest(monitor_snapshot_json_test SOURCES snapshot_json_test.cpp LIBS satyrr::monitor_core LABELS unit)
satyrr_add_gtest(monitor_sse_test SOURCES sse_test.cpp LIBS satyrr::monitor_core LABELS unit)
# The shipped monitor config and the recording tools' security files (demo and packaged).
satyrr_add_gtest(monitor_config_test SOURCES monitor_config_test.cpp LIBS satyrr_monitor_app satyrr::test_support
                 LABELS unit)
target_compile_definitions(monitor_config_test PRIVATE SATYRR_CONFIG_DIR="${PROJECT_SOURCE_DIR}/deploy/config"
  SATYRR_PACKAGED_ETC="${PROJECT_SOURCE_DIR}/deploy/packaging/etc")

# The monitor's participant creates no DataWriter (own DDS participant: label loopback).
satyrr_add_gtest(monitor_is_read_only_test SOURCES monitor_is_read_only_test.cpp LIBS satyrr_monitor_app
                 LABELS loopback TIMEOUT 60)
target_compile_definitions(monitor_is_read_only_test PRIVATE SATYRR_TEST_DOMAIN_ID=186
  SATYRR_PROFILES_FILE="${PROJECT_SOURCE_DIR}/deploy/dds/satyrr_profiles.xml")

# Both agents and the monitor, the page in headless Chromium driven over the DevTools
# protocol by cdp_page_probe.py (python3 standard library). RUN_SERIAL: Chromium loads both
# cores while the agents' loops run. The screenshot stays in this build folder.
# DESIGN (why not the test's first form, one `chromium --headless --virtual-time-budget=1000`
# per look: --dump-dom at 20 updates, --dump-dom at 40, then --screenshot at 40, same
# profile; it passed 5 runs, then failed 4 of 5): in each failing run (their temp folders
# survived) both --dump-dom loads had finished (BALANCING at 20 updates, TELEOPERATED at 40),
# and the third Chromium, the --screenshot load, started 1 s later and never finished: its
# profile's session log has its start and no exit, it was still writing its profile 70 s
# on, no "bytes written", and the test's 90 s wait ran out. --virtual-time-budget lets the
# budget run only while no fetch is pending, and the page's event stream (/events) is a
# fetch that never ends unless the page closes it (?frames=N), so every look depended on
# Chromium's virtual-time machinery ending exactly right; the old form, rerun 5 + 5 times
# here at load 12-14 (two builds beside it), passed every time, so what made that one step
# hang is Chromium-internal and was not reproduced. This form has no virtual time, no
# --dump-dom or --screenshot mode and one Chromium start (7-15 s on this machine): the page
# stays open on the live stream and is read with Runtime.evaluate, the PNG comes from
# Page.captureScreenshot.
satyrr_agent_test(monitor_page_in_browser_test 189 SOURCES monitor_page_in_browser_test.cpp LIBS satyrr::test_dds
                  LABELS loopback TIMEOUT 300)
target_compile_definitions(monitor_page_in_browser_test PRIVATE SATYRR_MONITOR="$<TARGET_FILE:satyrr_monitor>"
  SATYRR_ARTEFACT_DIR="${CMAKE_CURRENT_BINARY_DIR}" SATYRR_CDP_PROBE="${CMAKE_CURRENT_SOURCE_DIR}/cdp_page_probe.py")
add_dependencies(monitor_page_in_browser_test satyrr_monitor)
set_tests_properties(monitor_page_in_browser_test PROPERTIES RUN_SERIAL TRUE)
