# Operator side. Pure cores and device backends live in subdirectories; the agent's main is thin.
add_subdirectory(core)
add_subdirectory(sim)
add_subdirectory(io)

# satyrr::hmi_loop — the operator loop (HmiLoop), its scripted input and the simulated operator
# device: no DDS, threads or clocks.
add_library(satyrr_hmi_loop STATIC app/hmi_loop.cpp app/scripted_profile.cpp app/operator_model.cpp
                                   app/simulated_operator_device.cpp)
target_include_directories(satyrr_hmi_loop PUBLIC app)
target_link_libraries(satyrr_hmi_loop PUBLIC satyrr::hmi_core satyrr::hmi_io satyrr::hmi_sim PRIVATE satyrr::warnings)
add_library(satyrr::hmi_loop ALIAS satyrr_hmi_loop)

add_library(satyrr_hmi_app STATIC app/hmi_config.cpp app/operator_fifo.cpp app/hmi_dds_edge.cpp)
target_include_directories(satyrr_hmi_app PUBLIC app)
target_link_libraries(satyrr_hmi_app PUBLIC satyrr::agent satyrr::hmi_loop satyrr::dds satyrr::idl
                      PRIVATE satyrr::warnings)
add_executable(hmi_agent app/main.cpp app/hmi_agent.cpp app/hmi_report.cpp)
target_link_libraries(hmi_agent PRIVATE satyrr_hmi_app satyrr::msg_names satyrr::warnings)
