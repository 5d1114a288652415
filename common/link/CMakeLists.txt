# satyrr::link — link monitor of the data path: sequence accounting, sessions, one-way
# latency, RTT / clock offset from the echo, windowed histograms, LinkStats snapshot.
# Pure: no DDS, no clocks, no threads; stamps come in as arguments.
add_library(satyrr_link STATIC
  src/link_format.cpp
  src/link_monitor.cpp
  src/link_monitor_config.cpp
  src/rtt_estimator.cpp
  src/sequence_tracker.cpp
  src/stream_monitor.cpp
  src/windowed_histogram.cpp)
target_include_directories(satyrr_link PUBLIC include)
target_link_libraries(satyrr_link PUBLIC satyrr::common PRIVATE satyrr::warnings)
add_library(satyrr::link ALIAS satyrr_link)
add_subdirectory(config)
