# satyrr::robot_io — Mini Cheetah codec, SocketCAN bus, motor manager, VN-100 parser and
# serial backend, and the simulated Mini Cheetah firmware (the frame-level simulated
# devices over the plant are satyrr::robot_sim_io, robot_agent/sim_io). Pure codecs/parsers have no
# sockets or clocks; the backends sit at the edges (UniqueFd and the clocks from satyrr::os;
# robot_io_config parses its YAML section here, an I/O library, with satyrr::config).
add_library(satyrr_robot_io STATIC
  src/mini_cheetah_codec.cpp
  src/vn100_packet.cpp
  src/vn100_parser.cpp
  src/can_budget.cpp
  src/socketcan_bus.cpp
  src/mini_cheetah_motor_set.cpp
  src/position_tracker.cpp
  src/sim_mini_cheetah_firmware.cpp
  src/robot_io_config.cpp
  src/serial_port.cpp
  src/vn100_imu_sample.cpp
  src/vn100_sample_check.cpp
  src/sensor_clock_map.cpp
  src/vn100_serial_imu.cpp)
target_include_directories(satyrr_robot_io PUBLIC include)
target_link_libraries(satyrr_robot_io PUBLIC satyrr::common satyrr::os satyrr::config satyrr::robot_devices
                      PRIVATE satyrr::warnings)
add_library(satyrr::robot_io ALIAS satyrr_robot_io)
