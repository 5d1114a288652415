# satyrr_monitor: the pure core (snapshot JSON, SSE framing) as unit tests; the read-only
# participant and the page in a real browser as loopback tests.
satyrr_add_gtest(monitor_snapshot_json_test SOURCES snapshot_json_test.cpp LIBS satyrr::monitor_core LABELS unit)
satyrr_add_gtest(monitor_sse_test SOURCES sse_test.cpp LIBS satyrr::monitor_core LABELS unit)

# The monitor's participant creates no DataWriter (own DDS participant: label loopback).
satyrr_add_gtest(monitor_is_read_only_test SOURCES monitor_is_read_only_test.cpp LIBS satyrr_monitor_app
                 LABELS loopback TIMEOUT 60)
target_compile_definitions(monitor_is_read_only_test PRIVATE SATYRR_TEST_DOMAIN_ID=186
  SATYRR_PROFILES_FILE="${PROJECT_SOURCE_DIR}/deploy/dds/satyrr_profiles.xml")

# Both agents and the monitor, the page in headless Chromium (RUN_SERIAL: Chromium loads
# both cores while the agents' loops run). The screenshot stays in this build folder.
satyrr_agent_test(monitor_page_in_browser_test 185 SOURCES monitor_page_in_browser_test.cpp LIBS satyrr::test_dds
                  LABELS loopback TIMEOUT 240)
target_compile_definitions(monitor_page_in_browser_test PRIVATE SATYRR_MONITOR="$<TARGET_FILE:satyrr_monitor>"
  SATYRR_ARTEFACT_DIR="${CMAKE_CURRENT_BINARY_DIR}")
add_dependencies(monitor_page_in_browser_test satyrr_monitor)
set_tests_properties(monitor_page_in_browser_test PROPERTIES RUN_SERIAL TRUE)
