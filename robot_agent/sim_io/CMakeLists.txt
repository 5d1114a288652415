# satyrr::robot_sim_io — the frame-level simulated devices: simulated Mini Cheetah firmware
# on an in-process virtual CAN bus driving the plant, and a simulated VN-100 emitting real
# binary packets into the parser. No clocks, no threads: simulated time only. The `sim_bus:`
# YAML parser is satyrr::robot_sim_io_config (config/).
add_library(satyrr_robot_sim_io STATIC
  src/sim_bus_config.cpp
  src/plant_joints.cpp
  src/virtual_can_bus.cpp
  src/sim_vn100_imu.cpp
  src/frame_level_sim_devices.cpp)
target_include_directories(satyrr_robot_sim_io PUBLIC include)
target_link_libraries(satyrr_robot_sim_io
  PUBLIC satyrr::robot_io satyrr::robot_sim satyrr::common satyrr::robot_devices
  PRIVATE satyrr::warnings)
add_library(satyrr::robot_sim_io ALIAS satyrr_robot_sim_io)
add_subdirectory(config)
