# Robot hardware I/O tests. unit: pure codecs/parsers and fakes; socketcan: real SocketCAN
# (inside a user-mode-linux guest on kernels without AF_CAN, see tests/uml/README.md).
satyrr_add_gtest(robot_io_codec_tests
  SOURCES mini_cheetah_codec_test.cpp
  LIBS satyrr::robot_io
  LABELS unit
  TIMEOUT 30)
satyrr_add_gtest(robot_io_vn100_tests
  SOURCES vn100_parser_test.cpp
  LIBS satyrr::robot_io
  LABELS unit
  TIMEOUT 60)
satyrr_add_gtest(robot_io_motor_manager_tests
  SOURCES motor_manager_test.cpp
  LIBS satyrr::robot_io
  LABELS unit fault
  TIMEOUT 30)
