# Frame-level simulated devices. unit: the pieces (virtual bus, firmware on the plant, VN-100
# packet stream, config); sim: the deployed controller balancing the robot through them.
set(SATYRR_SIM_IO_CONFIGS
  SATYRR_ROBOT_MODEL_YAML="${PROJECT_SOURCE_DIR}/deploy/config/robot_model.yaml"
  SATYRR_ROBOT_IO_YAML="${PROJECT_SOURCE_DIR}/deploy/config/robot_io.yaml")

satyrr_add_gtest(sim_io_unit_tests
  SOURCES virtual_can_bus_test.cpp sim_vn100_imu_test.cpp sim_bus_config_test.cpp
  LIBS satyrr::robot_loop satyrr::robot_sim_io satyrr::robot_control satyrr::robot_control_config
       satyrr::robot_sim_config satyrr::robot_sim_io_config
  LABELS unit
  TIMEOUT 60)
target_compile_definitions(sim_io_unit_tests PRIVATE ${SATYRR_SIM_IO_CONFIGS})

satyrr_add_gtest(sim_io_closed_loop_tests
  SOURCES frame_level_balance_test.cpp wheel_range_drive_test.cpp disturbance_observer_sim_test.cpp
  LIBS satyrr::robot_loop satyrr::robot_sim_io satyrr::robot_control satyrr::robot_control_config
       satyrr::robot_sim_config satyrr::robot_sim_io_config
  LABELS sim
  TIMEOUT 300)
target_compile_definitions(sim_io_closed_loop_tests PRIVATE ${SATYRR_SIM_IO_CONFIGS})
