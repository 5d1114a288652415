add_executable(mujoco_plant_bench mujoco_plant_bench.cpp)
target_link_libraries(mujoco_plant_bench PRIVATE satyrr_bench_support satyrr::robot_sim_mujoco satyrr::robot_loop
                      satyrr::robot_sim_config satyrr::robot_control_config satyrr::warnings)
target_compile_definitions(mujoco_plant_bench PRIVATE
  SATYRR_ROBOT_MODEL_YAML="${PROJECT_SOURCE_DIR}/deploy/config/robot_model.yaml")
