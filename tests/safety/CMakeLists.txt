satyrr_add_gtest(robot_safety_unit_tests
  SOURCES
    safety_supervisor_test.cpp
    safety_authority_test.cpp
    safety_link_test.cpp
    safety_estop_test.cpp
    safety_session_test.cpp
    safety_fault_test.cpp
    safety_command_test.cpp
    safety_peers_test.cpp
    safety_config_test.cpp
    safety_checkin_test.cpp
    safety_restored_latch_test.cpp
  LIBS satyrr::robot_safety satyrr::robot_safety_config satyrr::robot_persistence
  LABELS unit
  TIMEOUT 30)
target_compile_definitions(robot_safety_unit_tests PRIVATE
  SATYRR_SAFETY_EXAMPLE_YAML="${PROJECT_SOURCE_DIR}/robot_agent/safety/robot_safety.example.yaml")
satyrr_add_gtest(robot_safety_wire_tests
  SOURCES safety_wire_test.cpp
  LIBS satyrr::robot_safety satyrr::robot_devices satyrr::msg_names satyrr_robot_safety_wire
  LABELS unit
  TIMEOUT 30)

# The latency judgement with the link monitor and the robot configs (SAFETY.md).
satyrr_add_gtest(safety_latency_judgement_tests
  SOURCES safety_latency_judgement_test.cpp
  LIBS satyrr::robot_loop satyrr::robot_safety satyrr::robot_safety_config satyrr::link satyrr::link_config satyrr::config
  LABELS unit
  TIMEOUT 60)
target_compile_definitions(safety_latency_judgement_tests PRIVATE
  SATYRR_ROBOT_CONFIG="${PROJECT_SOURCE_DIR}/deploy/config/robot.yaml"
  SATYRR_ROBOT_SIM_CONFIG="${PROJECT_SOURCE_DIR}/deploy/config/sim/robot.yaml"
  SATYRR_ROBOT_PACKAGED_CONFIG="${PROJECT_SOURCE_DIR}/deploy/packaging/etc/robot.yaml"
  SATYRR_ROBOT_FAULT_CONFIG="${PROJECT_SOURCE_DIR}/tests/fault/config/robot.yaml"
  SATYRR_SAFETY_EXAMPLE_YAML="${PROJECT_SOURCE_DIR}/robot_agent/safety/robot_safety.example.yaml")

# The transition table: next_state() against SAFETY.md's machine-readable table, read from the
# source tree (a changed row fails it).
satyrr_add_gtest(robot_safety_state_table_tests
  SOURCES state_table_test.cpp
  LIBS satyrr::robot_safety
  LABELS unit
  TIMEOUT 60)
target_compile_definitions(robot_safety_state_table_tests PRIVATE
  SATYRR_SAFETY_MD="${PROJECT_SOURCE_DIR}/robot_agent/safety/SAFETY.md")

# Today's supervisor against the frozen reference (reference_supervisor/), in lock-step.
add_subdirectory(reference_supervisor)
satyrr_add_gtest(robot_safety_lockstep_tests
  SOURCES supervisor_lockstep_test.cpp
  LIBS satyrr::robot_safety satyrr_reference_supervisor
  LABELS unit
  TIMEOUT 120)
