# The robot agent's own step over the simulated plant (closed loop, no DDS).
satyrr_add_gtest(robot_core_sim_tests SOURCES robot_core_sim_test.cpp LIBS satyrr_robot_app LABELS sim TIMEOUT 120)
target_compile_definitions(robot_core_sim_tests PRIVATE SATYRR_ROBOT_YAML="${PROJECT_SOURCE_DIR}/deploy/config/robot.yaml")
# The robot's DDS edge: the IDL converted to the loop's plain samples (no participant).
satyrr_add_gtest(robot_dds_edge_unit_tests SOURCES robot_dds_edge_test.cpp LIBS satyrr_robot_dds_edge LABELS unit TIMEOUT 30)
# The robot's wire conversions, shared by the DDS edge and the experiment harness.
satyrr_add_gtest(robot_wire_convert_unit_tests SOURCES robot_wire_convert_test.cpp LIBS satyrr_robot_dds_edge
                 LABELS unit TIMEOUT 30)
# A VN-100 sending CRC-valid NaN / out-of-range / frozen-clock packets, through the packet-level
# simulated IMU into the agent's step: an IMU fault at the supervisor.
satyrr_add_gtest(hostile_imu_sim_tests SOURCES hostile_imu_sim_test.cpp LIBS satyrr_robot_app LABELS sim TIMEOUT 120)
target_compile_definitions(hostile_imu_sim_tests PRIVATE SATYRR_ROBOT_YAML="${PROJECT_SOURCE_DIR}/deploy/config/robot.yaml")
# Issue 27 item 6: the start-up window before the first IMU sample (no sample yet = stale), the
# packet-level simulated VN-100 held back, on the agent's step: the state timeline from start.
satyrr_add_gtest(startup_window_sim_tests SOURCES startup_window_sim_test.cpp LIBS satyrr_robot_app
                 LABELS sim TIMEOUT 120)
target_compile_definitions(startup_window_sim_tests PRIVATE
                           SATYRR_ROBOT_YAML="${PROJECT_SOURCE_DIR}/deploy/config/robot.yaml")
