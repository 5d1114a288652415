satyrr_add_gtest(hmi_mapping_tests
  SOURCES mapping_test.cpp pilot_profile_test.cpp lean_calibration_test.cpp
  LIBS satyrr::hmi_core satyrr::hmi_core_config
  LABELS unit
  TIMEOUT 30)
target_compile_definitions(hmi_mapping_tests PRIVATE SATYRR_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
satyrr_add_gtest(hmi_force_plate_tests
  SOURCES force_plate_test.cpp
  LIBS satyrr::hmi_core satyrr::hmi_core_config
  LABELS unit
  TIMEOUT 30)
target_compile_definitions(hmi_force_plate_tests PRIVATE SATYRR_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
satyrr_add_gtest(hmi_spring_tests
  SOURCES torso_spring_test.cpp force_feedback_test.cpp
  LIBS satyrr::hmi_sim satyrr::hmi_core_config
  LABELS unit
  TIMEOUT 60)
target_compile_definitions(hmi_spring_tests PRIVATE SATYRR_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
satyrr_add_gtest(hmi_pipeline_sim_tests
  SOURCES pipeline_closed_loop_test.cpp
  LIBS satyrr::hmi_sim satyrr::hmi_core_config
  LABELS sim
  TIMEOUT 60)
target_compile_definitions(hmi_pipeline_sim_tests PRIVATE SATYRR_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
satyrr_add_gtest(hmi_io_unit_tests
  SOURCES iocontroller_protocol_test.cpp joystick_test.cpp io_sequence_check_test.cpp
  LIBS satyrr::hmi_io
  LABELS unit
  TIMEOUT 30)
target_compile_definitions(hmi_io_unit_tests PRIVATE SATYRR_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
satyrr_add_gtest(hmi_iocontroller_udp_tests
  SOURCES iocontroller_udp_test.cpp
  LIBS satyrr::hmi_io
  LABELS loopback
  TIMEOUT 30)
add_dependencies(hmi_iocontroller_udp_tests satyrr_iocontroller_sim)
target_compile_definitions(hmi_iocontroller_udp_tests PRIVATE SATYRR_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  SATYRR_IOSIM_EXE="$<TARGET_FILE:satyrr_iocontroller_sim>")
satyrr_add_gtest(hmi_loop_tests
  SOURCES hmi_loop_test.cpp
  LIBS satyrr::hmi_loop satyrr::hmi_io
  LABELS unit
  TIMEOUT 30)
target_compile_definitions(hmi_loop_tests PRIVATE SATYRR_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
