# The cost of in-agent recording: both agents' loop lateness and the command latency with
# recording off vs on, side by side in one run.
add_executable(recording_cost_bench recording_cost_bench.cpp)
target_link_libraries(recording_cost_bench PRIVATE satyrr::test_support yaml-cpp satyrr::warnings)
target_compile_definitions(recording_cost_bench PRIVATE
  SATYRR_ROBOT_AGENT="$<TARGET_FILE:robot_agent>" SATYRR_HMI_AGENT="$<TARGET_FILE:hmi_agent>"
  SATYRR_CONFIG_DIR="${PROJECT_SOURCE_DIR}/deploy/config")
add_dependencies(recording_cost_bench robot_agent hmi_agent)
