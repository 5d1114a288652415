satyrr_add_gtest(link_unit_tests
  SOURCES sequence_tracker_test.cpp stream_monitor_test.cpp rtt_estimator_test.cpp link_monitor_test.cpp randomised_channel_test.cpp
  LIBS satyrr::link satyrr::link_config
  LABELS unit
  TIMEOUT 60)
