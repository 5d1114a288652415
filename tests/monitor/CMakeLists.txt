# satyrr_monitor: the pure core (snapshot JSON, SSE framing) as unit tests; the read-only
# participant as a loopback test. (The headless-Chromium page test was taken out: it failed
# 4 of its last 5 runs at its 100 s wait, cause not found; issue 17's note.)
satyrr_add_gtest(monitor_snapshot_json_test SOURCES snapshot_json_test.cpp LIBS satyrr::monitor_core LABELS unit)
satyrr_add_gtest(monitor_sse_test SOURCES sse_test.cpp LIBS satyrr::monitor_core LABELS unit)

# The monitor's participant creates no DataWriter (own DDS participant: label loopback).
satyrr_add_gtest(monitor_is_read_only_test SOURCES monitor_is_read_only_test.cpp LIBS satyrr_monitor_app
                 LABELS loopback TIMEOUT 60)
target_compile_definitions(monitor_is_read_only_test PRIVATE SATYRR_TEST_DOMAIN_ID=186
  SATYRR_PROFILES_FILE="${PROJECT_SOURCE_DIR}/deploy/dds/satyrr_profiles.xml")
