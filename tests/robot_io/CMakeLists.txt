# Robot hardware I/O tests. unit: pure codecs/parsers and fakes; socketcan: real SocketCAN
# (inside a user-mode-linux guest on kernels without AF_CAN, see tests/uml/README.md).
satyrr_add_gtest(robot_io_codec_tests
  SOURCES mini_cheetah_codec_test.cpp position_tracker_test.cpp
  LIBS satyrr::robot_io
  LABELS unit
  TIMEOUT 30)
satyrr_add_gtest(robot_io_vn100_tests
  SOURCES vn100_parser_test.cpp vn100_sample_check_test.cpp sensor_clock_map_test.cpp
  LIBS satyrr::robot_io
  LABELS unit
  TIMEOUT 60)
satyrr_add_gtest(robot_io_motor_manager_tests
  SOURCES motor_manager_test.cpp
  LIBS satyrr::robot_io
  LABELS unit fault
  TIMEOUT 30)

# ---- socketcan: real SocketCAN on vcan0 -------------------------------------------------
# On a kernel without AF_CAN (this machine, CI) the wrapper boots a user-mode-linux guest
# (tests/uml) whose assets the uml_guest_assets fixture fetches into the build tree on the
# first run (or: cmake --build build --target uml_guest).
set(SATYRR_UML_GUEST_DIR ${CMAKE_BINARY_DIR}/uml-guest)
set(SATYRR_UML_SCRIPTS ${PROJECT_SOURCE_DIR}/tests/uml)
add_custom_target(uml_guest COMMAND ${SATYRR_UML_SCRIPTS}/prepare_guest.sh ${SATYRR_UML_GUEST_DIR}
                  COMMENT "Preparing the user-mode-linux guest for socketcan tests" VERBATIM)
add_test(NAME uml_guest_assets COMMAND ${SATYRR_UML_SCRIPTS}/prepare_guest.sh ${SATYRR_UML_GUEST_DIR})
set_tests_properties(uml_guest_assets PROPERTIES FIXTURES_SETUP uml_guest LABELS socketcan TIMEOUT 600)

function(robot_io_socketcan_test name)
  cmake_parse_arguments(T "" "TIMEOUT" "SOURCES;LIBS;DEPENDS;ENVIRONMENT" ${ARGN})
  add_executable(${name} ${T_SOURCES})
  target_link_libraries(${name} PRIVATE ${T_LIBS} GTest::gtest GTest::gtest_main satyrr::warnings)
  if(T_DEPENDS)
    add_dependencies(${name} ${T_DEPENDS})
  endif()
  math(EXPR guest_timeout "${T_TIMEOUT} - 5")
  add_test(NAME ${name}
           COMMAND ${SATYRR_UML_SCRIPTS}/run_socketcan_test.sh ${SATYRR_UML_GUEST_DIR} ${guest_timeout}
                   -- $<TARGET_FILE:${name}> ${T_ARGS})
  set_tests_properties(${name} PROPERTIES LABELS socketcan TIMEOUT ${T_TIMEOUT} FIXTURES_REQUIRED uml_guest
                                          RESOURCE_LOCK vcan0)
  if(T_ENVIRONMENT)
    set_tests_properties(${name} PROPERTIES ENVIRONMENT "${T_ENVIRONMENT}")
  endif()
endfunction()

robot_io_socketcan_test(robot_io_socketcan_tests
  SOURCES socketcan_bus_test.cpp
  LIBS satyrr::robot_io
  TIMEOUT 60)

robot_io_socketcan_test(robot_io_sim_motors_tests
  SOURCES sim_motors_process_test.cpp
  LIBS satyrr::robot_io
  DEPENDS satyrr_sim_motors
  ENVIRONMENT SATYRR_SIM_MOTORS=$<TARGET_FILE:satyrr_sim_motors>
  TIMEOUT 90)

satyrr_add_gtest(robot_io_config_tests
  SOURCES robot_io_config_test.cpp
  LIBS satyrr::robot_io
  LABELS unit
  TIMEOUT 30)
target_compile_definitions(robot_io_config_tests PRIVATE
  SATYRR_ROBOT_IO_YAML="${PROJECT_SOURCE_DIR}/deploy/config/robot_io.yaml")

satyrr_add_gtest(robot_io_serial_imu_tests
  SOURCES vn100_serial_imu_test.cpp
  LIBS satyrr::robot_io
  LABELS unit
  TIMEOUT 30)
