# Whole-system tests: both agents as processes over real Fast DDS. Each test has its own DDS
# domain id, so a parallel ctest never mixes their traffic.
function(satyrr_agent_test name domain_id)
  cmake_parse_arguments(A "" "TIMEOUT" "SOURCES;LABELS;LIBS" ${ARGN})
  satyrr_add_gtest(${name} SOURCES ${A_SOURCES} LIBS satyrr::test_support yaml-cpp fastrtps ${A_LIBS}
                   LABELS ${A_LABELS} TIMEOUT ${A_TIMEOUT})
  target_compile_definitions(${name} PRIVATE
    SATYRR_TEST_DOMAIN_ID=${domain_id}
    SATYRR_ROBOT_AGENT="$<TARGET_FILE:robot_agent>"
    SATYRR_HMI_AGENT="$<TARGET_FILE:hmi_agent>"
    SATYRR_CONFIG_DIR="${PROJECT_SOURCE_DIR}/deploy/config"
    SATYRR_TEST_CONFIG_DIR="${CMAKE_CURRENT_SOURCE_DIR}/config"
    SATYRR_PROFILES_FILE="${PROJECT_SOURCE_DIR}/deploy/dds/satyrr_profiles.xml")
  add_dependencies(${name} robot_agent hmi_agent)
endfunction()

satyrr_agent_test(agents_exchange_commands_test 101 SOURCES agents_exchange_commands_test.cpp
                  LABELS loopback TIMEOUT 90)
satyrr_agent_test(bad_config_is_rejected_test 102 SOURCES bad_config_is_rejected_test.cpp
                  LABELS loopback TIMEOUT 120)
satyrr_agent_test(setup_failure_exits_1_test 104 SOURCES setup_failure_exits_1_test.cpp
                  LABELS loopback TIMEOUT 240)
satyrr_agent_test(link_monitor_measures_injected_loss_test 103 SOURCES link_monitor_measures_injected_loss_test.cpp
                  LABELS loopback TIMEOUT 90)
satyrr_agent_test(safety_system_test 110 SOURCES safety_system_test.cpp LIBS satyrr::test_dds satyrr::msg_names
                  LABELS loopback TIMEOUT 300)
# SIGTERM of a driving robot: settle then cut, exit 0 (RUN_SERIAL: its stop is timed in wall time).
satyrr_agent_test(shutdown_settle_then_cut_test 135 SOURCES shutdown_settle_then_cut_test.cpp LIBS satyrr::test_dds
                  LABELS loopback TIMEOUT 120)
set_tests_properties(shutdown_settle_then_cut_test PROPERTIES RUN_SERIAL TRUE)
# Force feedback end to end (issue 19): domain 232 (Fast DDS takes ids up to 232 only).
satyrr_agent_test(force_feedback_system_test 232 SOURCES force_feedback_system_test.cpp LIBS satyrr::test_dds
                  LABELS loopback TIMEOUT 180)
satyrr_agent_test(hmi_system_test 120 SOURCES hmi_system_test.cpp LIBS satyrr::test_dds satyrr::hmi_io
                  LABELS loopback TIMEOUT 300)
# Reads the scheduling of every thread of both agents: RUN_SERIAL, it pins the loops.
satyrr_agent_test(agent_threads_scheduling_test 140 SOURCES agent_threads_scheduling_test.cpp
                  LABELS loopback TIMEOUT 90)
set_tests_properties(agent_threads_scheduling_test PROPERTIES RUN_SERIAL TRUE)
# Both agents with the allocation counter (tests/support) preloaded: no allocation in a loop
# step; the positive control is tests/alloc_counter's probe.
satyrr_agent_test(agents_do_not_allocate_in_loop_steps_test 141 SOURCES agents_do_not_allocate_in_loop_steps_test.cpp
                  LABELS loopback TIMEOUT 120)
target_compile_definitions(agents_do_not_allocate_in_loop_steps_test PRIVATE
  SATYRR_ALLOC_COUNTER_LIB="$<TARGET_FILE:satyrr_alloc_counter>"
  SATYRR_ALLOC_COUNTER_PROBE="$<TARGET_FILE:alloc_counter_probe>")
add_dependencies(agents_do_not_allocate_in_loop_steps_test satyrr_alloc_counter alloc_counter_probe)
# stress-ng on both cores for 30 s: RUN_SERIAL (it loads the whole machine and judges latency).
satyrr_agent_test(teleop_holds_under_cpu_stress_test 142 SOURCES teleop_holds_under_cpu_stress_test.cpp
                  LABELS loopback TIMEOUT 120)
set_tests_properties(teleop_holds_under_cpu_stress_test PROPERTIES RUN_SERIAL TRUE)
# Issue 14's robot-side rules end to end: e-stop check-in (timed: RUN_SERIAL), latch store
# fail-safe, balancing only on the operator's enable. Domains 165-169.
satyrr_agent_test(checkin_system_test 165 SOURCES checkin_system_test.cpp
                  LIBS satyrr::test_dds satyrr::msg_names satyrr::robot_persistence LABELS loopback TIMEOUT 300)
set_tests_properties(checkin_system_test PROPERTIES RUN_SERIAL TRUE)

# Issue 25: two named robots and their HMIs on one domain; a third HMI naming a controlled
# robot refused, one naming an absent robot arms nothing. Five agents at once: run alone.
satyrr_agent_test(named_robots_test 175 SOURCES named_robots_test.cpp LIBS satyrr::test_dds
                  LABELS loopback TIMEOUT 120)
set_tests_properties(named_robots_test PROPERTIES RUN_SERIAL TRUE)
