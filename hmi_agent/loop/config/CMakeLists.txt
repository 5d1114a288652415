# satyrr::hmi_loop_config — the YAML side of the HMI loop (the scripted profile), with
# file:line: key errors; the loop itself (satyrr::hmi_loop) is a pure core.
add_library(satyrr_hmi_loop_config STATIC src/scripted_profile_yaml.cpp)
target_include_directories(satyrr_hmi_loop_config PUBLIC include)
target_link_libraries(satyrr_hmi_loop_config PUBLIC satyrr::hmi_loop satyrr::config PRIVATE satyrr::warnings)
add_library(satyrr::hmi_loop_config ALIAS satyrr_hmi_loop_config)
