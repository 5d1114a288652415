# Operator side. Pure cores, device backends and the loop step live in subdirectories; the
# agent's main is thin.
add_subdirectory(core)
add_subdirectory(sim)
add_subdirectory(io)
add_subdirectory(loop)

add_library(satyrr_hmi_app STATIC app/hmi_config.cpp app/operator_fifo.cpp app/hmi_dds_edge.cpp)
target_include_directories(satyrr_hmi_app PUBLIC app)
target_link_libraries(satyrr_hmi_app PUBLIC satyrr::agent satyrr::hmi_loop satyrr::dds satyrr::idl
                      PRIVATE satyrr::warnings)
add_executable(hmi_agent app/main.cpp app/hmi_agent.cpp app/hmi_report.cpp)
target_link_libraries(hmi_agent PRIVATE satyrr_hmi_app satyrr::msg_names satyrr::warnings)
