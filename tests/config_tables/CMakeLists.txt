# The config structs' field tables: the generated examples against the shipped config files
# (every shipped key is in a table; the table keys a file leaves out are reported), the
# examples read back as the defaults, and the three walks of one table agreeing.
satyrr_add_gtest(config_tables_unit_tests
  SOURCES config_example_test.cpp config_table_walk_test.cpp
  LIBS satyrr::config_examples satyrr::robot_safety_config satyrr::robot_control_config
       satyrr::robot_sim_config
       satyrr::robot_sim_io_config
       satyrr::hmi_core_config satyrr::robot_io
       satyrr::experiment_core satyrr::experiment_config
       satyrr::link_config satyrr::agent
       satyrr::config yaml-cpp
  LABELS unit
  TIMEOUT 30)
target_compile_definitions(config_tables_unit_tests PRIVATE
  SATYRR_CONFIG_DIR="${PROJECT_SOURCE_DIR}/deploy/config"
  SATYRR_EXPERIMENTS_DIR="${PROJECT_SOURCE_DIR}/deploy/experiments"
  SATYRR_SAFETY_EXAMPLE_YAML="${PROJECT_SOURCE_DIR}/robot_agent/safety/robot_safety.example.yaml")
