satyrr_add_gtest(hmi_mapping_tests
  SOURCES mapping_test.cpp pilot_profile_test.cpp
  LIBS satyrr::hmi_core
  LABELS unit
  TIMEOUT 30)
target_compile_definitions(hmi_mapping_tests PRIVATE SATYRR_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
