# satyrr::hmi_sim_config — pilot script files -> PilotScript, the simulated operator's goal,
# with file:line: key errors.
add_library(satyrr_hmi_sim_config STATIC src/pilot_script_yaml.cpp src/operator_goal_yaml.cpp)
target_include_directories(satyrr_hmi_sim_config PUBLIC include)
target_link_libraries(satyrr_hmi_sim_config PUBLIC satyrr::hmi_sim satyrr::config PRIVATE satyrr::warnings)
add_library(satyrr::hmi_sim_config ALIAS satyrr_hmi_sim_config)
