# satyrr::robot_core — the robot's pure control step (RobotCore: the safety supervisor and
# the balance controller as RobotLoop's core), used by the agent, the experiment harness, the
# tests and the control benchmark. A pure core (tests/architecture): no DDS, YAML, clocks or I/O.
add_library(satyrr_robot_core STATIC src/robot_core.cpp)
target_include_directories(satyrr_robot_core PUBLIC include)
target_link_libraries(satyrr_robot_core PUBLIC satyrr::robot_loop satyrr::robot_control satyrr::robot_safety
                      PRIVATE satyrr::warnings)
add_library(satyrr::robot_core ALIAS satyrr_robot_core)
