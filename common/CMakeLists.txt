# satyrr::common — config validation, real-time loop runner, lock-free slot, histogram.
# No DDS here: satyrr::dds (common/dds) wraps Fast DDS for the agents.
add_library(satyrr_common STATIC
  src/config_reader.cpp
  src/histogram.cpp
  src/loop_timer.cpp
  src/realtime.cpp)
target_include_directories(satyrr_common PUBLIC include)
target_link_libraries(satyrr_common PUBLIC yaml-cpp Threads::Threads PRIVATE satyrr::warnings)
add_library(satyrr::common ALIAS satyrr_common)
add_subdirectory(dds)
add_subdirectory(link)
add_subdirectory(agent)
add_subdirectory(msg_names)
