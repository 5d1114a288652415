# satyrr::robot_sim_io_config — a `sim_bus:` section -> SimBusConfig, with file:line: key
# errors, then the core's validate().
add_library(satyrr_robot_sim_io_config STATIC src/sim_bus_config_yaml.cpp)
target_include_directories(satyrr_robot_sim_io_config PUBLIC include)
target_link_libraries(satyrr_robot_sim_io_config PUBLIC satyrr::robot_sim_io satyrr::config PRIVATE satyrr::warnings)
add_library(satyrr::robot_sim_io_config ALIAS satyrr_robot_sim_io_config)
