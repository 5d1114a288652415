# satyrr::link_config — the `link:` section of an agent config -> LinkMonitorConfig, with
# file:line: key errors, then the core's validate().
add_library(satyrr_link_config STATIC src/link_monitor_config_yaml.cpp)
target_include_directories(satyrr_link_config PUBLIC include)
target_link_libraries(satyrr_link_config PUBLIC satyrr::link satyrr::config PRIVATE satyrr::warnings)
add_library(satyrr::link_config ALIAS satyrr_link_config)
