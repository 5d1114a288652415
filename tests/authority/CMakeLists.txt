# Issue 14, control authority without DDS Security: a test-tree participant (DdsObserver, built
# from the project's own IDL) makes each naive forgery against live robot_agent + hmi_agent
# processes (simulated devices, security off). RUN_SERIAL: both agents' real-time loops, a
# 10 kHz flood, and verdicts on loop overruns. satyrr_agent_test: tests/loopback.
satyrr_agent_test(forged_control_is_rejected_test 160 SOURCES forged_control_is_rejected_test.cpp
                  LIBS satyrr::test_dds LABELS loopback TIMEOUT 300)
target_include_directories(forged_control_is_rejected_test PRIVATE ${PROJECT_SOURCE_DIR}/tests/loopback)
set_tests_properties(forged_control_is_rejected_test PROPERTIES RUN_SERIAL TRUE)

# Issue 27 item 1: a restored e-stop latch (latch file `hmi 1 local 0`) is not taken over by a
# forged writer's assertion and reset (robot_agent alone, security off); the local reset clears it.
satyrr_agent_test(restored_latch_is_not_taken_over_test 171
                  SOURCES restored_latch_is_not_taken_over_test.cpp
                  LIBS satyrr::test_dds satyrr::robot_persistence LABELS loopback TIMEOUT 120)
target_include_directories(restored_latch_is_not_taken_over_test PRIVATE
                           ${PROJECT_SOURCE_DIR}/tests/loopback)
set_tests_properties(restored_latch_is_not_taken_over_test PROPERTIES RUN_SERIAL TRUE)

# The attack windows' verdict (held_window.hpp) as a plain function: a measured host stall's
# stale SAFE_STOP is excused, every other departure fails (made-up RobotState runs, no system).
add_library(satyrr_held_window STATIC held_window.cpp)
target_include_directories(satyrr_held_window PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(satyrr_held_window PUBLIC satyrr::test_support satyrr::idl PRIVATE satyrr::warnings)
satyrr_add_gtest(held_window_unit_test SOURCES held_window_unit_test.cpp LIBS satyrr_held_window
                 LABELS unit)
target_link_libraries(forged_control_is_rejected_test PRIVATE satyrr_held_window)
