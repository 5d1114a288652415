# Robot side. Pure cores and device backends live in subdirectories; the agent's main is thin.
add_library(satyrr_robot_devices INTERFACE)
target_include_directories(satyrr_robot_devices INTERFACE devices/include)
add_library(satyrr::robot_devices ALIAS satyrr_robot_devices)

add_executable(robot_agent app/main.cpp app/robot_agent.cpp app/robot_config.cpp)
target_include_directories(robot_agent PRIVATE app)
target_link_libraries(robot_agent PRIVATE satyrr::agent satyrr::dds satyrr::idl satyrr::robot_devices satyrr::warnings)
add_subdirectory(io)
add_subdirectory(sim_motors)
add_subdirectory(control)
add_subdirectory(sim)
add_subdirectory(sim_io)
add_subdirectory(safety)
