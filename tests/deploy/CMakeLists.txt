# Deployment: sd_notify, host check, Debian package, systemd units, installed agents.
satyrr_add_gtest(systemd_notify_test SOURCES systemd_notify_test.cpp LIBS satyrr::agent
                 LABELS unit TIMEOUT 30)
satyrr_add_gtest(host_check_core_test SOURCES host_check_core_test.cpp LIBS satyrr::host_check_core
                 LABELS unit TIMEOUT 30)

# The compiler launcher that keeps each compile's warnings (the test command's -Werror on the
# demo's build/ tree without reconfiguring it).
add_test(NAME warning_log_keeps_warnings_beside_objects_test
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/warning_log_test.sh ${PROJECT_SOURCE_DIR}/cmake/satyrr-warning-log
                 ${CMAKE_CXX_COMPILER} ${CMAKE_CURRENT_BINARY_DIR}/warning_log)
set_tests_properties(warning_log_keeps_warnings_beside_objects_test PROPERTIES LABELS unit TIMEOUT 60)

# Shell-level deployment tests (label `deploy`): the package is built once by a fixture.
set(_deploy_tests ${CMAKE_CURRENT_SOURCE_DIR})
set(_pkg_dir ${CMAKE_BINARY_DIR}/deploy-test)
function(satyrr_deploy_test name timeout)
  add_test(NAME ${name} COMMAND ${ARGN})
  set_tests_properties(${name} PROPERTIES LABELS deploy TIMEOUT ${timeout} SKIP_RETURN_CODE 77)
endfunction()

satyrr_deploy_test(satyrr_package_builds 180
  ${_deploy_tests}/package_build.sh ${CMAKE_BINARY_DIR}/CPackConfig.cmake ${_pkg_dir})
set_tests_properties(satyrr_package_builds PROPERTIES FIXTURES_SETUP satyrr_package RESOURCE_LOCK satyrr_package)
satyrr_deploy_test(package_holds_expected_files_test 60
  ${_deploy_tests}/package_contents_test.sh ${_pkg_dir} ${_deploy_tests}/expected_package_files.txt)
satyrr_deploy_test(systemd_units_pass_verify_test 60 ${_deploy_tests}/systemd_units_verify_test.sh ${_pkg_dir})
# Hardened units: systemd-analyze security --offline exposure at most 2.0 (1.9 now, 9.2 before).
satyrr_deploy_test(systemd_units_exposure_is_at_most_2_test 60
  ${_deploy_tests}/systemd_units_exposure_test.sh ${_pkg_dir} 20)
# The hardened units' real time without capabilities (NoNewPrivileges, empty bounding set,
# the unit's Limit* lines). Domain 169: shared with checkin_system_test, which is RUN_SERIAL.
satyrr_deploy_test(rt_rights_without_capabilities_test 60
  ${_deploy_tests}/rt_rights_without_capabilities_test.sh $<TARGET_FILE:robot_agent>
  ${PROJECT_SOURCE_DIR}/deploy/config/robot.yaml ${CMAKE_CURRENT_BINARY_DIR}/rt_rights 169)
satyrr_deploy_test(installed_agents_run_sim_profile_in_loopback_test 60
  ${_deploy_tests}/installed_agents_loopback_test.sh ${_pkg_dir} 103)
set_tests_properties(package_holds_expected_files_test systemd_units_pass_verify_test
                     systemd_units_exposure_is_at_most_2_test
                     installed_agents_run_sim_profile_in_loopback_test
                     PROPERTIES FIXTURES_REQUIRED satyrr_package)

satyrr_deploy_test(host_check_fake_machines_exit_status_test 30
  ${_deploy_tests}/host_check_fake_machine_test.sh $<TARGET_FILE:satyrr_host_check> ${CMAKE_CURRENT_BINARY_DIR}/fake_machines)
satyrr_deploy_test(can_up_applies_configured_bitrate_test 30
  ${_deploy_tests}/can_up_dry_run_test.sh ${PROJECT_SOURCE_DIR}/deploy/can/satyrr-can-up)
satyrr_deploy_test(agents_discover_through_discovery_server_test 60
  ${_deploy_tests}/discovery_server_test.sh $<TARGET_FILE:robot_agent> $<TARGET_FILE:hmi_agent>
  ${PROJECT_SOURCE_DIR}/deploy/dds/satyrr_profiles.xml ${CMAKE_CURRENT_BINARY_DIR}/discovery_server 21811)
