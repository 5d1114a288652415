# Robot side. Pure cores and device backends live in subdirectories; the agent's main is thin.
add_library(satyrr_robot_devices INTERFACE)
target_include_directories(satyrr_robot_devices INTERFACE devices/include)
add_library(satyrr::robot_devices ALIAS satyrr_robot_devices)
add_subdirectory(control)
add_subdirectory(sim)
