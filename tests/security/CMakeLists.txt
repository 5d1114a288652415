# Issue 14, DDS Security. unit: the config gate of both agents (real backend or two-host
# profile without security refused, allow_insecure accepted with its warning), the security
# section's checks, the certificate-date verdicts. security: both agents as processes with
# certificates made by deploy/security/satyrr-pki in the test's temp folder (RUN_SERIAL: both
# agents' real-time loops, several runs).
satyrr_add_gtest(security_gate_unit_tests SOURCES security_gate_test.cpp
                 LIBS satyrr_robot_app satyrr_hmi_app LABELS unit TIMEOUT 30)
target_compile_definitions(security_gate_unit_tests PRIVATE SATYRR_CONFIG_DIR="${PROJECT_SOURCE_DIR}/deploy/config")

# Restart is not re-enable, through both agents' loaders (balance_start, auto_arm, check-in).
satyrr_add_gtest(operator_rules_config_unit_tests SOURCES operator_rules_config_test.cpp
                 LIBS satyrr_robot_app satyrr_hmi_app LABELS unit TIMEOUT 30)
target_compile_definitions(operator_rules_config_unit_tests PRIVATE
  SATYRR_CONFIG_DIR="${PROJECT_SOURCE_DIR}/deploy/config"
  SATYRR_PACKAGED_ETC="${PROJECT_SOURCE_DIR}/deploy/packaging/etc")

satyrr_add_gtest(secure_agents_test SOURCES secure_agents_test.cpp
                 LIBS satyrr::test_support satyrr::test_dds yaml-cpp LABELS security TIMEOUT 400)
target_compile_definitions(secure_agents_test PRIVATE
  SATYRR_TEST_DOMAIN_ID=150
  SATYRR_SECURE_AUTHORITY_DOMAIN_ID=164
  SATYRR_PKI="${PROJECT_SOURCE_DIR}/deploy/security/satyrr-pki"
  SATYRR_ROBOT_AGENT="$<TARGET_FILE:robot_agent>"
  SATYRR_HMI_AGENT="$<TARGET_FILE:hmi_agent>"
  SATYRR_CONFIG_DIR="${PROJECT_SOURCE_DIR}/deploy/config"
  SATYRR_PROFILES_FILE="${PROJECT_SOURCE_DIR}/deploy/dds/satyrr_profiles.xml")
add_dependencies(secure_agents_test robot_agent hmi_agent)
set_tests_properties(secure_agents_test PROPERTIES RUN_SERIAL TRUE)

# Issue 17 under DDS Security: satyrr_record, satyrr_monitor and satyrr_bag replay with their
# own identities (recorder, monitor, replay) beside both secured agents. Domains 187 (the
# recorded session) and 188 (the replay into a fresh robot). RUN_SERIAL like the agents' test.
satyrr_add_gtest(secured_recording_and_monitor_test SOURCES secured_recording_and_monitor_test.cpp
                 LIBS satyrr::test_support satyrr::bag yaml-cpp LABELS security TIMEOUT 300)
target_compile_definitions(secured_recording_and_monitor_test PRIVATE
  SATYRR_TEST_DOMAIN_ID=187
  SATYRR_PKI="${PROJECT_SOURCE_DIR}/deploy/security/satyrr-pki"
  SATYRR_ROBOT_AGENT="$<TARGET_FILE:robot_agent>"
  SATYRR_HMI_AGENT="$<TARGET_FILE:hmi_agent>"
  SATYRR_RECORD="$<TARGET_FILE:satyrr_record>"
  SATYRR_BAG="$<TARGET_FILE:satyrr_bag>"
  SATYRR_MONITOR="$<TARGET_FILE:satyrr_monitor>"
  SATYRR_CONFIG_DIR="${PROJECT_SOURCE_DIR}/deploy/config"
  SATYRR_PROFILES_FILE="${PROJECT_SOURCE_DIR}/deploy/dds/satyrr_profiles.xml")
add_dependencies(secured_recording_and_monitor_test robot_agent hmi_agent satyrr_record satyrr_bag satyrr_monitor)
set_tests_properties(secured_recording_and_monitor_test PROPERTIES RUN_SERIAL TRUE)
