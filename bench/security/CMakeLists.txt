# The cost of DDS Security on the command path: latency p50/p99/p99.9 and CPU per agent,
# security off vs on in one run.
add_executable(dds_security_bench dds_security_bench.cpp)
target_link_libraries(dds_security_bench PRIVATE satyrr::test_support yaml-cpp satyrr::warnings)
target_compile_definitions(dds_security_bench PRIVATE
  SATYRR_ROBOT_AGENT="$<TARGET_FILE:robot_agent>" SATYRR_HMI_AGENT="$<TARGET_FILE:hmi_agent>"
  SATYRR_CONFIG_DIR="${PROJECT_SOURCE_DIR}/deploy/config"
  SATYRR_PKI="${PROJECT_SOURCE_DIR}/deploy/security/satyrr-pki")
add_dependencies(dds_security_bench robot_agent hmi_agent)
