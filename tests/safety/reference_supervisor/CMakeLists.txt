# FROZEN REFERENCE, tests only: the safety supervisor before issue 24 item 4, in namespace
# satyrr::robot::safety_reference (reference_supervisor.hpp). Linked by the lock-step test
# only, never by an agent.
add_library(satyrr_reference_supervisor STATIC
  reference_command_check.cpp
  reference_supervisor.cpp
  reference_supervisor_arming.cpp
  reference_supervisor_control.cpp
  reference_supervisor_health.cpp)
target_include_directories(satyrr_reference_supervisor PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(satyrr_reference_supervisor PUBLIC satyrr::robot_safety PRIVATE satyrr::warnings)
