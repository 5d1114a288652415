# satyrr::robot_sim_config — the `sim:` section of robot_model.yaml -> SimConfig, with
# file:line: key errors, then the core's validate().
add_library(satyrr_robot_sim_config STATIC src/sim_config_yaml.cpp)
target_include_directories(satyrr_robot_sim_config PUBLIC include)
target_link_libraries(satyrr_robot_sim_config PUBLIC satyrr::robot_sim satyrr::config PRIVATE satyrr::warnings)
add_library(satyrr::robot_sim_config ALIAS satyrr_robot_sim_config)
