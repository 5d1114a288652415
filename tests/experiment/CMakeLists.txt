# The experiment harness (experiment/, issue 18): its pure parts (unit), the plant's
# integration rate by convergence and the whole lock-step chain over the courses (sim).
satyrr_add_gtest(experiment_core_unit_tests
  SOURCES experiment_core_test.cpp
  LIBS satyrr::experiment_core satyrr::experiment_config
  LABELS unit
  TIMEOUT 30)
target_compile_definitions(experiment_core_unit_tests PRIVATE SATYRR_EXPERIMENTS_DIR="${PROJECT_SOURCE_DIR}/deploy/experiments")

satyrr_add_gtest(plant_rate_convergence_test
  SOURCES plant_rate_convergence_test.cpp
  LIBS satyrr::experiment_config satyrr::robot_loop satyrr::robot_sim satyrr::robot_control
  LABELS sim
  TIMEOUT 120)
target_compile_definitions(plant_rate_convergence_test PRIVATE SATYRR_EXPERIMENTS_DIR="${PROJECT_SOURCE_DIR}/deploy/experiments")

satyrr_add_gtest(experiment_chain_sim_tests
  SOURCES experiment_chain_test.cpp
  LIBS satyrr_experiment_app
  LABELS sim
  TIMEOUT 300)
target_compile_definitions(experiment_chain_sim_tests PRIVATE SATYRR_EXPERIMENTS_DIR="${PROJECT_SOURCE_DIR}/deploy/experiments")

# The command: satyrr_experiment -> report, tables, trace (CSV + bag read by satyrr_bag) ->
# satyrr_plot --experiment figures.
satyrr_add_gtest(satyrr_experiment_command_test
  SOURCES satyrr_experiment_command_test.cpp
  LABELS sim
  TIMEOUT 120)
target_compile_definitions(satyrr_experiment_command_test PRIVATE
  SATYRR_EXPERIMENT="$<TARGET_FILE:satyrr_experiment>" SATYRR_BAG="$<TARGET_FILE:satyrr_bag>"
  SATYRR_PLOT="${PROJECT_BINARY_DIR}/recorder/tools/satyrr_plot")
add_dependencies(satyrr_experiment_command_test satyrr_experiment satyrr_bag)
