# satyrr::robot_persistence — what the robot agent keeps across a restart, on disk (file I/O,
# fsync: set-up, the status thread and shutdown only, never in the loop): the e-stop latch
# store and its saver, and the run marker. What a finding means at start-up is the safety
# core's rule (safety::supervisor_start()).
add_library(satyrr_robot_persistence STATIC
  src/estop_latch_store.cpp
  src/run_marker.cpp)
target_include_directories(satyrr_robot_persistence PUBLIC include)
target_link_libraries(satyrr_robot_persistence PUBLIC satyrr::robot_safety PRIVATE satyrr::warnings)
add_library(satyrr::robot_persistence ALIAS satyrr_robot_persistence)
