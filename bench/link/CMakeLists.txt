# Prints the link monitor's cost per sample (ns, p50/p99/p99.9/max).
add_executable(link_monitor_cost_bench link_monitor_cost_bench.cpp)
target_link_libraries(link_monitor_cost_bench PRIVATE satyrr::link satyrr::os satyrr::warnings)

# The monitor's latency inside the running agents next to bare Fast DDS and CycloneDDS
# ping-pongs, idle and under stress-ng, with CPU per process.
add_executable(dds_pingpong_bench dds_pingpong_bench.cpp)
target_link_libraries(dds_pingpong_bench PRIVATE satyrr::agent satyrr::dds satyrr::idl satyrr::os satyrr::test_support yaml-cpp
                      satyrr::warnings)
target_compile_definitions(dds_pingpong_bench PRIVATE
  SATYRR_ROBOT_AGENT="$<TARGET_FILE:robot_agent>" SATYRR_HMI_AGENT="$<TARGET_FILE:hmi_agent>"
  SATYRR_CONFIG_DIR="${PROJECT_SOURCE_DIR}/deploy/config"
  SATYRR_PROFILES_FILE="${PROJECT_SOURCE_DIR}/deploy/dds/satyrr_profiles.xml")
add_dependencies(dds_pingpong_bench robot_agent hmi_agent)
