# What the closed-loop benchmarks share (timed sim devices, the scenario's reference).
add_library(satyrr_bench_support INTERFACE)
target_include_directories(satyrr_bench_support INTERFACE support/include)
target_link_libraries(satyrr_bench_support INTERFACE satyrr::robot_sim satyrr::robot_control)
# Benchmarks: programs that print figures (never timed tests).
add_executable(loop_lateness_bench loop_lateness_bench.cpp)
target_link_libraries(loop_lateness_bench PRIVATE satyrr::os satyrr::test_support yaml-cpp satyrr::warnings)
target_compile_definitions(loop_lateness_bench PRIVATE
  SATYRR_ROBOT_AGENT="$<TARGET_FILE:robot_agent>" SATYRR_HMI_AGENT="$<TARGET_FILE:hmi_agent>"
  SATYRR_CONFIG_DIR="${PROJECT_SOURCE_DIR}/deploy/config")
add_dependencies(loop_lateness_bench robot_agent hmi_agent)
add_subdirectory(link)
# bench
add_subdirectory(hmi)
add_subdirectory(control)
add_subdirectory(wire)
add_subdirectory(security)
add_subdirectory(recorder)
add_subdirectory(experiment)
add_subdirectory(sim_mujoco)
