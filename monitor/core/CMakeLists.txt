# satyrr::monitor_core — pure: a snapshot of what the monitor shows, its JSON and the
# server-sent events framing. No DDS, no sockets, no clocks (unit-tested).
add_library(satyrr_monitor_core STATIC src/snapshot_json.cpp src/sse.cpp)
target_include_directories(satyrr_monitor_core PUBLIC include)
target_link_libraries(satyrr_monitor_core PRIVATE satyrr::warnings)
add_library(satyrr::monitor_core ALIAS satyrr_monitor_core)
