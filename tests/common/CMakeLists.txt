satyrr_add_gtest(common_unit_tests
  SOURCES config_reader_test.cpp histogram_test.cpp latest_slot_test.cpp loop_timer_test.cpp
  LIBS satyrr::common
  LABELS unit
  TIMEOUT 30)
