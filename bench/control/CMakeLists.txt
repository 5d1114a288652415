add_executable(control_bench control_bench.cpp)
target_link_libraries(control_bench PRIVATE satyrr_bench_support satyrr::robot_loop satyrr::robot_sim satyrr::robot_control satyrr::common satyrr::warnings)
