# satyrr::robot_persistence: the e-stop latch file (atomic save, corrupt and missing files) and
# its saver beside the supervisor.
satyrr_add_gtest(robot_persistence_unit_tests
  SOURCES estop_latch_store_test.cpp
  LIBS satyrr::robot_persistence satyrr::robot_safety
  LABELS unit
  TIMEOUT 30)
