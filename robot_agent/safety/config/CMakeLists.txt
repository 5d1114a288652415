# satyrr::robot_safety_config — the `safety:` section of robot.yaml -> SafetyConfig, with
# file:line: key errors, then the core's validate().
add_library(satyrr_robot_safety_config STATIC src/safety_config_yaml.cpp)
target_include_directories(satyrr_robot_safety_config PUBLIC include)
target_link_libraries(satyrr_robot_safety_config PUBLIC satyrr::robot_safety satyrr::config PRIVATE satyrr::warnings)
add_library(satyrr::robot_safety_config ALIAS satyrr_robot_safety_config)
