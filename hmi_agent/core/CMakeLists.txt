# satyrr::hmi_core — pure HMI math: force plate, torso kinematics, spring, mappings, pipeline,
# the configs and their validate(). The YAML parsers are satyrr::hmi_core_config (config/).
add_library(satyrr_hmi_core STATIC
  src/piecewise_mapping.cpp
  src/tilt_derivative_filter.cpp
  src/pilot_profile.cpp
  src/force_plate.cpp
  src/torso_kinematics.cpp
  src/torso_force_renderer.cpp
  src/force_feedback_renderer.cpp
  src/hmi_config.cpp
  src/hmi_pipeline.cpp
  src/lean_calibration.cpp)
target_include_directories(satyrr_hmi_core PUBLIC include)
target_link_libraries(satyrr_hmi_core PUBLIC satyrr::common Eigen3::Eigen PRIVATE satyrr::warnings)
add_library(satyrr::hmi_core ALIAS satyrr_hmi_core)
add_subdirectory(config)
