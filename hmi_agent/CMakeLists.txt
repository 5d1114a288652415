# Operator side. Pure cores and device backends live in subdirectories; the agent's main is thin.
add_subdirectory(core)
add_subdirectory(sim)
add_subdirectory(io)

add_library(satyrr_hmi_app STATIC app/hmi_config.cpp app/scripted_profile.cpp app/operator_model.cpp
                                  app/operator_fifo.cpp)
target_include_directories(satyrr_hmi_app PUBLIC app)
target_link_libraries(satyrr_hmi_app PUBLIC satyrr::agent satyrr::hmi_core satyrr::hmi_io satyrr::hmi_sim
                      PRIVATE satyrr::warnings)
add_executable(hmi_agent app/main.cpp app/hmi_agent.cpp app/hmi_report.cpp)
target_link_libraries(hmi_agent PRIVATE satyrr_hmi_app satyrr::robot_safety satyrr::dds satyrr::idl satyrr::warnings)
