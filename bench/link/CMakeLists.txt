# Prints the link monitor's cost per sample (ns, p50/p99/p99.9/max).
add_executable(link_monitor_cost_bench link_monitor_cost_bench.cpp)
target_link_libraries(link_monitor_cost_bench PRIVATE satyrr::link satyrr::warnings)
