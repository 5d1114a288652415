# Tests by area; every test carries a CTest label (unit, sim, loopback, socketcan, fault).
add_subdirectory(common)
add_subdirectory(control)
