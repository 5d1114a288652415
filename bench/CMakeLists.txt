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
