# The experiment harness (issue 18): the paper's courses, pilots and results table in
# simulation. core: pure (course, judge, planner, pilot's mind, transport model, results);
# config: deploy/experiments/*.yaml; chain: one run of the whole lock-step chain (the agents'
# RobotLoop/HmiLoop, devices and IDL types); app: presets, runner, report, thin main.
add_library(satyrr_experiment_core STATIC core/src/course.cpp core/src/run_judge.cpp core/src/path_planner.cpp
            core/src/pilot_model.cpp core/src/transport_model.cpp core/src/results.cpp core/src/harness_config.cpp)
target_include_directories(satyrr_experiment_core PUBLIC core/include)
target_link_libraries(satyrr_experiment_core PUBLIC satyrr::common PRIVATE satyrr::warnings)
add_library(satyrr::experiment_core ALIAS satyrr_experiment_core)

add_library(satyrr_experiment_config STATIC config/src/experiment_config_yaml.cpp)
target_include_directories(satyrr_experiment_config PUBLIC config/include)
target_link_libraries(satyrr_experiment_config PUBLIC satyrr::experiment_core satyrr::config PRIVATE satyrr::warnings)
add_library(satyrr::experiment_config ALIAS satyrr_experiment_config)

# chain: run_course over its parts (lockstep_robot, lockstep_hmi, pilot_driver with the
# joystick_pipe, run_observer with trace_row) and the trace's CSV and bag (run_trace).
add_library(satyrr_experiment_chain STATIC chain/src/experiment_run.cpp chain/src/lockstep_robot.cpp
            chain/src/lockstep_hmi.cpp chain/src/joystick_pipe.cpp chain/src/pilot_driver.cpp
            chain/src/run_observer.cpp chain/src/trace_row.cpp chain/src/run_trace.cpp)
target_include_directories(satyrr_experiment_chain PUBLIC chain/include)
target_link_libraries(satyrr_experiment_chain PUBLIC satyrr::experiment_core
                      PRIVATE satyrr_robot_dds_edge satyrr_hmi_dds_edge satyrr_hmi_app satyrr::hmi_loop satyrr::recorder_dds satyrr::bag
                              satyrr::idl satyrr::warnings)
add_library(satyrr::experiment_chain ALIAS satyrr_experiment_chain)

add_library(satyrr_experiment_app STATIC app/presets.cpp app/experiment_runner.cpp app/report.cpp)
target_include_directories(satyrr_experiment_app PUBLIC app)
target_link_libraries(satyrr_experiment_app PUBLIC satyrr::experiment_chain satyrr::experiment_config Threads::Threads
                      PRIVATE satyrr::warnings)
add_executable(satyrr_experiment app/main.cpp)
target_link_libraries(satyrr_experiment PRIVATE satyrr_experiment_app CLI11::CLI11 satyrr::warnings)
target_compile_definitions(satyrr_experiment_app PUBLIC SATYRR_EXPERIMENTS_DEFAULT_DIR="${PROJECT_SOURCE_DIR}/deploy/experiments")
