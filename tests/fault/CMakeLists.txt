# Network-fault injection suite (issue 8): both agents in their own network namespaces joined
# by a veth pair, faults injected on the real packets (nftables drops, an NFQUEUE delayer,
# tbf; netem where the kernel has it). Needs root; skips with a reason otherwise.
find_package(PkgConfig REQUIRED)
pkg_check_modules(NFQ REQUIRED IMPORTED_TARGET libnetfilter_queue)

# The delayer's pure core (schedule) and the program around it.
add_library(satyrr_fault_delay_schedule STATIC delayer/delay_schedule.cpp)
target_include_directories(satyrr_fault_delay_schedule PUBLIC delayer)
target_link_libraries(satyrr_fault_delay_schedule PRIVATE satyrr::warnings)

add_executable(fault_delayer delayer/fault_delayer_main.cpp)
target_link_libraries(fault_delayer PRIVATE satyrr_fault_delay_schedule satyrr::os PkgConfig::NFQ satyrr::warnings)

add_library(satyrr_fault_harness STATIC
  harness/command.cpp harness/netem.cpp harness/netns_pair.cpp harness/nft_rules.cpp harness/scenario_table.cpp
  harness/scenario_run.cpp harness/scenario_checks.cpp harness/report.cpp)
target_include_directories(satyrr_fault_harness PUBLIC harness)
target_link_libraries(satyrr_fault_harness PUBLIC satyrr_fault_delay_schedule yaml-cpp
                      PRIVATE satyrr::os satyrr::test_support satyrr::warnings)

# Pure parts (schedule, rulesets, names, checks): no root, no network.
satyrr_add_gtest(fault_harness_unit_test SOURCES fault_harness_unit_test.cpp
                 LIBS satyrr_fault_harness LABELS fault unit TIMEOUT 30)

# The scenario table over real namespaces: ~14 scenarios of ~12 s each.
satyrr_add_gtest(fault_scenarios_test SOURCES fault_scenarios_test.cpp
                 LIBS satyrr_fault_harness LABELS fault TIMEOUT 600 RESOURCE_LOCK netns)
target_compile_definitions(fault_scenarios_test PRIVATE
  SATYRR_ROBOT_AGENT="$<TARGET_FILE:robot_agent>"
  SATYRR_HMI_AGENT="$<TARGET_FILE:hmi_agent>"
  SATYRR_FAULT_DELAYER="$<TARGET_FILE:fault_delayer>"
  SATYRR_FAULT_CONFIG_DIR="${CMAKE_CURRENT_SOURCE_DIR}/config"
  SATYRR_PROFILES_FILE="${PROJECT_SOURCE_DIR}/deploy/dds/satyrr_profiles.xml")
add_dependencies(fault_scenarios_test robot_agent hmi_agent fault_delayer)
# A skipped run (not root) shows as skipped in ctest, never as passed.
set_tests_properties(fault_scenarios_test PROPERTIES SKIP_REGULAR_EXPRESSION "\\[  SKIPPED \\]")
# The scenarios judge latency and loss of 1 kHz streams: run alone, never beside another
# process test (ctest -j2 otherwise pairs it with a loopback test on this 2-core machine).
set_tests_properties(fault_scenarios_test PROPERTIES RUN_SERIAL TRUE)

# Force feedback under 50 +- 10 ms of delay both ways (issue 19): the passivity controller
# observing only, then controlling; domain 232 (the suite uses 200-231).
satyrr_add_gtest(fault_force_feedback_test SOURCES fault_force_feedback_test.cpp
                 LIBS satyrr_fault_harness satyrr::test_support yaml-cpp LABELS fault TIMEOUT 300 RESOURCE_LOCK netns)
target_compile_definitions(fault_force_feedback_test PRIVATE
  SATYRR_ROBOT_AGENT="$<TARGET_FILE:robot_agent>"
  SATYRR_HMI_AGENT="$<TARGET_FILE:hmi_agent>"
  SATYRR_FAULT_DELAYER="$<TARGET_FILE:fault_delayer>"
  SATYRR_FAULT_CONFIG_DIR="${CMAKE_CURRENT_SOURCE_DIR}/config"
  SATYRR_DEPLOY_CONFIG_DIR="${PROJECT_SOURCE_DIR}/deploy/config"
  SATYRR_PROFILES_FILE="${PROJECT_SOURCE_DIR}/deploy/dds/satyrr_profiles.xml")
add_dependencies(fault_force_feedback_test robot_agent hmi_agent fault_delayer)
set_tests_properties(fault_force_feedback_test PROPERTIES SKIP_REGULAR_EXPRESSION "\\[  SKIPPED \\]" RUN_SERIAL TRUE)

# The netem path on real packets: directly where the kernel has sch_netem, else inside the
# user-mode-linux guest of tests/uml (assets: the uml_guest fixture of tests/robot_io).
add_executable(fault_netem_path_test fault_netem_path_test.cpp)
target_link_libraries(fault_netem_path_test PRIVATE satyrr_fault_harness GTest::gtest GTest::gtest_main satyrr::warnings)
add_test(NAME fault_netem_path_test
         COMMAND ${PROJECT_SOURCE_DIR}/tests/uml/run_netem_test.sh ${CMAKE_BINARY_DIR}/uml-guest 170
                 -- $<TARGET_FILE:fault_netem_path_test>)
set_tests_properties(fault_netem_path_test PROPERTIES LABELS fault TIMEOUT 180 FIXTURES_REQUIRED uml_guest)
