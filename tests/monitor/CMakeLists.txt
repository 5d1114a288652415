# satyrr_monitor: the pure core (snapshot JSON, SSE framing) as unit tests; the read-only
# participant and the page in a real browser as loopback tests.
satyrr_add_gtest(monitor_snapshot_json_test SOURCES snapshot_json_test.cpp LIBS satyrr::monitor_core LABELS unit)
satyrr_add_gtest(monitor_sse_test SOURCES sse_test.cpp LIBS satyrr::monitor_core LABELS unit)
