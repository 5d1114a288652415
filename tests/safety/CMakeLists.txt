satyrr_add_gtest(robot_safety_unit_tests
  SOURCES
    safety_supervisor_test.cpp
    safety_link_test.cpp
    safety_estop_test.cpp
    safety_session_test.cpp
    safety_fault_test.cpp
    safety_command_test.cpp
    safety_config_test.cpp
    estop_latch_store_test.cpp
  LIBS satyrr::robot_safety satyrr::robot_safety_config
  LABELS unit
  TIMEOUT 30)
target_compile_definitions(robot_safety_unit_tests PRIVATE
  SATYRR_SAFETY_EXAMPLE_YAML="${PROJECT_SOURCE_DIR}/robot_agent/safety/robot_safety.example.yaml")
satyrr_add_gtest(robot_safety_wire_tests
  SOURCES safety_wire_test.cpp
  LIBS satyrr::robot_safety satyrr::robot_devices satyrr::msg_names satyrr_robot_safety_wire
  LABELS unit
  TIMEOUT 30)
