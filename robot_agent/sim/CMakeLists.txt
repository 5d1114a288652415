# satyrr::robot_sim — the plant interface and the analytic plant (nonlinear WIP + yaw + legs) and its direct
# simulated MotorSet / Imu backends. No clocks, no threads: time advances in tick(). The
# `sim:` YAML parser is satyrr::robot_sim_config (config/).
add_library(satyrr_robot_sim STATIC
  src/sim_config.cpp
  src/plant.cpp
  src/analytic_plant.cpp
  src/sim_devices.cpp
  src/simulated_robot.cpp)
target_include_directories(satyrr_robot_sim PUBLIC include)
target_link_libraries(satyrr_robot_sim
  PUBLIC satyrr::robot_control satyrr::common satyrr::robot_devices Eigen3::Eigen
  PRIVATE satyrr::warnings)
add_library(satyrr::robot_sim ALIAS satyrr_robot_sim)
add_subdirectory(config)
