# satyrr::robot_safety — the safety supervisor state machine (pure), its config and its
# validate() (the YAML parser is satyrr::robot_safety_config, config/). No file I/O: the
# e-stop latch store and the run marker are satyrr::robot_persistence (robot_agent/persistence).
add_library(satyrr_robot_safety STATIC
  src/command_check.cpp
  src/operator_authority.cpp
  src/operator_intake.cpp
  src/safety_config.cpp
  src/safety_state.cpp
  src/safety_supervisor.cpp
  src/state_table.cpp
  src/latch_keeper.cpp
  src/link_judge.cpp
  src/device_health.cpp
  src/control_session.cpp
  src/checkin_watch.cpp
  src/arm_edge.cpp
  src/estop_settle.cpp
  src/supervisor_start.cpp)
target_include_directories(satyrr_robot_safety PUBLIC include)
target_link_libraries(satyrr_robot_safety PUBLIC satyrr::common PRIVATE satyrr::warnings)
add_library(satyrr::robot_safety ALIAS satyrr_robot_safety)
# The supervisor's wire values tied to idl/ (static_asserts only; built with everything, and
# by the unit test that checks the names both sides print).
add_library(satyrr_robot_safety_wire OBJECT src/safety_wire.cpp)
target_link_libraries(satyrr_robot_safety_wire PRIVATE satyrr::robot_safety satyrr::robot_devices satyrr::idl satyrr::warnings)
add_subdirectory(config)
