# Issue 14, control authority without DDS Security: a test-tree participant (DdsObserver, built
# from the project's own IDL) makes each naive forgery against live robot_agent + hmi_agent
# processes (simulated devices, security off). RUN_SERIAL: both agents' real-time loops, a
# 10 kHz flood, and verdicts on loop overruns. satyrr_agent_test: tests/loopback.
satyrr_agent_test(forged_control_is_rejected_test 160 SOURCES forged_control_is_rejected_test.cpp
                  LIBS satyrr::test_dds LABELS loopback TIMEOUT 300)
target_include_directories(forged_control_is_rejected_test PRIVATE ${PROJECT_SOURCE_DIR}/tests/loopback)
set_tests_properties(forged_control_is_rejected_test PROPERTIES RUN_SERIAL TRUE)
