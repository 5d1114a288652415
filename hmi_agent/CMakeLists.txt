# Operator side. Pure cores, device backends and the loop step live in subdirectories; the
# agent's main is thin.
add_subdirectory(core)
add_subdirectory(devices)
add_subdirectory(sim)
add_subdirectory(io)
add_subdirectory(loop)

add_library(satyrr_hmi_app STATIC app/hmi_agent_config.cpp app/operator_fifo.cpp)
target_include_directories(satyrr_hmi_app PUBLIC app)
target_link_libraries(satyrr_hmi_app PUBLIC satyrr::agent satyrr::hmi_loop satyrr::hmi_io satyrr::dds
                      PRIVATE satyrr::hmi_loop_config satyrr::hmi_sim_config satyrr::warnings)
# The edge and the executable see the IDL: once per wire flavour (cmake/SatyrrWireFlavour.cmake;
# hmi_agent speaks SATYRR_WIRE_MAJOR, hmi_agent_wire_v<N> the test flavour's major).
foreach(major IN LISTS SATYRR_WIRE_MAJORS)
  satyrr_wire_suffix(${major} sfx)
  add_library(satyrr_hmi_dds_edge${sfx} STATIC app/hmi_dds_edge.cpp app/hmi_wire_convert.cpp)
  target_link_libraries(satyrr_hmi_dds_edge${sfx} PUBLIC satyrr_hmi_app satyrr_agent_wire${sfx} satyrr_idl${sfx} satyrr::agent_recording satyrr::recorder
                        PRIVATE satyrr::warnings)
  add_executable(hmi_agent${sfx} app/main.cpp app/hmi_agent.cpp app/hmi_report.cpp)
  target_link_libraries(hmi_agent${sfx} PRIVATE satyrr_hmi_dds_edge${sfx} satyrr_msg_names${sfx}
                        satyrr::warnings)
endforeach()
