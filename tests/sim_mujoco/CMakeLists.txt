# The MuJoCo plant (robot_agent/sim_mujoco): on its own against the analytic plant, and under
# the agent's own loop (RobotLoop<RobotCore>, frame-level devices) against the analytic plant.
satyrr_add_gtest(mujoco_plant_tests SOURCES mujoco_plant_test.cpp
                 LIBS satyrr::robot_sim_mujoco satyrr::robot_sim_config satyrr::robot_control_config
                      satyrr::alloc_counter
                 LABELS sim TIMEOUT 60)
target_compile_definitions(mujoco_plant_tests PRIVATE
  SATYRR_ROBOT_MODEL_YAML="${PROJECT_SOURCE_DIR}/deploy/config/robot_model.yaml"
  SATYRR_MJCF_FILE="${PROJECT_SOURCE_DIR}/robot_agent/sim_mujoco/model/satyrr.xml")
satyrr_add_gtest(mujoco_closed_loop_tests SOURCES mujoco_closed_loop_test.cpp
                 LIBS satyrr_robot_app LABELS sim TIMEOUT 300)
target_include_directories(mujoco_closed_loop_tests PRIVATE ${PROJECT_SOURCE_DIR}/tests/robot_app)
target_compile_definitions(mujoco_closed_loop_tests PRIVATE
  SATYRR_ROBOT_YAML="${PROJECT_SOURCE_DIR}/deploy/config/robot.yaml"
  SATYRR_ROBOT_MODEL_YAML="${PROJECT_SOURCE_DIR}/deploy/config/robot_model.yaml")
