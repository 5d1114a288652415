# Robot side. Pure cores and device backends live in subdirectories; the agent's main is thin.
add_library(satyrr_robot_devices INTERFACE)
target_include_directories(satyrr_robot_devices INTERFACE devices/include)
add_library(satyrr::robot_devices ALIAS satyrr_robot_devices)


add_subdirectory(io)
add_subdirectory(sim_motors)
add_subdirectory(control)
add_subdirectory(sim)
add_subdirectory(sim_mujoco)
add_subdirectory(sim_io)
add_subdirectory(safety)
add_subdirectory(persistence)
add_subdirectory(loop)
add_subdirectory(core)

# The agent: RobotLoop over the pure step (core/: RobotCore) and the devices chosen by config;
# its DDS edge; a thin main.
add_library(satyrr_robot_app STATIC app/robot_config.cpp app/robot_devices.cpp)
target_include_directories(satyrr_robot_app PUBLIC app)
target_link_libraries(satyrr_robot_app PUBLIC satyrr::agent satyrr::robot_core satyrr::robot_loop satyrr::robot_control satyrr::robot_safety
                      satyrr::robot_sim satyrr::robot_io satyrr::robot_sim_io satyrr::robot_devices
                      satyrr::robot_sim_mujoco
                      PRIVATE satyrr::robot_control_config satyrr::robot_safety_config satyrr::robot_sim_config
                              satyrr::robot_sim_io_config satyrr::warnings)
# The edge and the executable see the IDL: once per wire flavour (cmake/SatyrrWireFlavour.cmake;
# robot_agent speaks SATYRR_WIRE_MAJOR, robot_agent_wire_v<N> the test flavour's major).
foreach(major IN LISTS SATYRR_WIRE_MAJORS)
  satyrr_wire_suffix(${major} sfx)
  add_library(satyrr_robot_dds_edge${sfx} STATIC app/robot_dds_edge.cpp app/robot_wire_convert.cpp)
  target_link_libraries(satyrr_robot_dds_edge${sfx} PUBLIC satyrr_robot_app satyrr::dds satyrr_agent_wire${sfx} satyrr::agent_recording satyrr::recorder
                        satyrr_idl${sfx} PRIVATE satyrr::warnings)
  add_executable(robot_agent${sfx} app/main.cpp app/robot_agent.cpp app/robot_report.cpp)
  target_link_libraries(robot_agent${sfx} PRIVATE satyrr_robot_dds_edge${sfx} satyrr_msg_names${sfx} satyrr::robot_persistence
                        satyrr::warnings)
endforeach()
