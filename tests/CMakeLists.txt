# Tests by area; every test carries a CTest label (unit, sim, loopback, socketcan, fault).
add_subdirectory(support)
add_subdirectory(common)
add_subdirectory(loopback)
add_subdirectory(link)
add_subdirectory(robot_io)
add_subdirectory(hmi)
add_subdirectory(control)
add_subdirectory(safety)
