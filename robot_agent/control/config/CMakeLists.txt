# satyrr::robot_control_config — the YAML side of the control core: the `model:` and
# `control:` sections of robot_model.yaml into RobotModel / ControlConfig, with file:line: key
# errors, then the core's validate().
add_library(satyrr_robot_control_config STATIC src/robot_model_yaml.cpp src/control_config_yaml.cpp)
target_include_directories(satyrr_robot_control_config PUBLIC include)
target_link_libraries(satyrr_robot_control_config PUBLIC satyrr::robot_control satyrr::config PRIVATE satyrr::warnings)
add_library(satyrr::robot_control_config ALIAS satyrr_robot_control_config)
