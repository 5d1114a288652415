# satyrr::hmi_sim — simulated pilot (body model + script) producing raw HMI sensor values, and
# the simulated operator's decision (operator_model: a lean toward a mark). Pure; pilot script
# files and the goal are read by satyrr::hmi_sim_config (config/).
add_library(satyrr_hmi_sim STATIC
  src/operator_model.cpp
  src/pilot_script.cpp
  src/simulated_pilot.cpp)
target_include_directories(satyrr_hmi_sim PUBLIC include)
target_link_libraries(satyrr_hmi_sim PUBLIC satyrr::hmi_core PRIVATE satyrr::warnings)
add_library(satyrr::hmi_sim ALIAS satyrr_hmi_sim)
add_subdirectory(config)
add_executable(satyrr_iocontroller_sim app/iocontroller_sim_main.cpp)
target_link_libraries(satyrr_iocontroller_sim PRIVATE satyrr::hmi_sim satyrr::hmi_sim_config satyrr::hmi_core_config
                      satyrr::hmi_io satyrr::os CLI11::CLI11 satyrr::warnings)
