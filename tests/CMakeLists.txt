# Tests by area; every test carries a CTest label (unit, sim, loopback, socketcan, fault).
add_subdirectory(support)
add_subdirectory(common)
add_subdirectory(loopback)
add_subdirectory(deploy)
