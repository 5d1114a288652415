# satyrr::robot_safety — the safety supervisor state machine (pure), its config and its
# validate() (the YAML parser is satyrr::robot_safety_config, config/), and the
# e-stop latch store (file I/O, used at setup and from the status thread only).
add_library(satyrr_robot_safety STATIC
  src/command_check.cpp
  src/estop_latch_store.cpp
  src/safety_config.cpp
  src/safety_state.cpp
  src/safety_supervisor.cpp)
target_include_directories(satyrr_robot_safety PUBLIC include)
target_link_libraries(satyrr_robot_safety PUBLIC satyrr::common PRIVATE satyrr::warnings)
add_library(satyrr::robot_safety ALIAS satyrr_robot_safety)
add_subdirectory(config)
