# satyrr::robot_control — pure balance-control core: WIP model, ZOH, DARE/LQR, estimator,
# PD controllers, reference generator and the BalanceController facade, the configs and
# their validate(). Eigen only; the YAML parsers are satyrr::robot_control_config (config/).
add_library(satyrr_robot_control STATIC
  src/robot_model.cpp
  src/wip_model.cpp
  src/discretise.cpp
  src/dare.cpp
  src/control_config.cpp
  src/balance_gain.cpp
  src/state_estimator.cpp
  src/reference_generator.cpp
  src/balance_controller.cpp
  src/disturbance_observer.cpp)
target_include_directories(satyrr_robot_control PUBLIC include)
target_link_libraries(satyrr_robot_control
  PUBLIC Eigen3::Eigen satyrr::common satyrr::robot_devices
  PRIVATE satyrr::warnings)
add_library(satyrr::robot_control ALIAS satyrr_robot_control)
add_subdirectory(config)
