# satyrr::robot_loop — the robot's loop step (RobotLoop: read devices -> step core -> write
# devices -> tick), DDS-free and clock-free, shared by the agent, the test harnesses and the
# control benchmark; its plain inputs (command and operator samples, link snapshot mapping)
# and ControllerCore, the balance controller alone as a step core.
add_library(satyrr_robot_loop STATIC src/robot_loop.cpp)
target_include_directories(satyrr_robot_loop PUBLIC include)
target_link_libraries(satyrr_robot_loop
  PUBLIC satyrr::robot_devices satyrr::robot_control satyrr::robot_safety satyrr::link satyrr::common
  PRIVATE satyrr::warnings)
add_library(satyrr::robot_loop ALIAS satyrr_robot_loop)
