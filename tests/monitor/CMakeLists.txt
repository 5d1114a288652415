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
# DESIGN (why not `chromium --dump-dom --virtual-time-budget`, the test's first form, which
# passed 5 runs then failed 4 of 5): --virtual-time-budget pauses virtual time while any fetch
# is pending, and the page's event stream (/events) is a fetch that never ends, so that form
# depended on the page closing its stream after N updates (?frames=N) before Chromium would
# dump at all; and it started a new Chromium for each look (three per run, each 7-15 s of
# start-up on this shared 2-core machine, measured at load 12), with 90 s per start. A slow
# start, an event stream that dropped and reconnected (EventSource retries on a virtual-time
# timer that never runs while a fetch is pending), or any look that did not reach N updates
# left Chromium waiting until the test's wait ran out. One Chromium with the page open and
# read over CDP has no virtual time, one start-up (timed and printed by the probe) and no
# dependence on the stream ending.
satyrr_agent_test(monitor_page_in_browser_test 189 SOURCES monitor_page_in_browser_test.cpp LIBS satyrr::test_dds
                  LABELS loopback TIMEOUT 300)
target_compile_definitions(monitor_page_in_browser_test PRIVATE SATYRR_MONITOR="$<TARGET_FILE:satyrr_monitor>"
  SATYRR_ARTEFACT_DIR="${CMAKE_CURRENT_BINARY_DIR}" SATYRR_CDP_PROBE="${CMAKE_CURRENT_SOURCE_DIR}/cdp_page_probe.py")
add_dependencies(monitor_page_in_browser_test satyrr_monitor)
set_tests_properties(monitor_page_in_browser_test PROPERTIES RUN_SERIAL TRUE)
