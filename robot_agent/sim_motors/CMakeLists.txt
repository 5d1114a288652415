# satyrr_sim_motors: simulated Mini Cheetah motors answering on a real CAN interface.
add_executable(satyrr_sim_motors main.cpp)
target_link_libraries(satyrr_sim_motors PRIVATE satyrr::robot_io CLI11::CLI11 satyrr::warnings)
