satyrr_add_gtest(robot_safety_unit_tests
  SOURCES
    safety_supervisor_test.cpp
    safety_link_test.cpp
    safety_estop_test.cpp
    safety_session_test.cpp
    safety_fault_test.cpp
    safety_command_test.cpp
  LIBS satyrr::robot_safety
  LABELS unit
  TIMEOUT 30)
