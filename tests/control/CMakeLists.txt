satyrr_add_gtest(control_unit_tests
  SOURCES wip_model_test.cpp dare_test.cpp balance_gain_test.cpp config_test.cpp
          reference_generator_test.cpp balance_controller_test.cpp disturbance_observer_test.cpp
  LIBS satyrr::robot_control satyrr::robot_control_config
  LABELS unit
  TIMEOUT 60)
target_compile_definitions(control_unit_tests PRIVATE
  SATYRR_ROBOT_MODEL_YAML="${PROJECT_SOURCE_DIR}/deploy/config/robot_model.yaml")

satyrr_add_gtest(control_sim_tests
  SOURCES balance_sim_test.cpp plant_test.cpp
  LIBS satyrr::robot_loop satyrr::robot_sim satyrr::robot_control satyrr::robot_sim_config
       satyrr::robot_control_config
  LABELS sim
  TIMEOUT 300)
target_compile_definitions(control_sim_tests PRIVATE
  SATYRR_ROBOT_MODEL_YAML="${PROJECT_SOURCE_DIR}/deploy/config/robot_model.yaml")
