# RobotLoop, the robot's one loop step (read devices -> core -> write -> tick), on fake
# devices and a recording core, and lock-step on the SimulatedRobot.
satyrr_add_gtest(robot_loop_unit_tests
  SOURCES robot_loop_test.cpp
  LIBS satyrr::robot_loop satyrr::robot_sim
  LABELS unit
  TIMEOUT 30)
