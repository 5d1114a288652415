# satyrr::hmi_core_config — the YAML side of the HMI core: hmi_devices.yaml sections and pilot
# profiles -> HmiConfig, ForcePlateConfig, TorsoGeometry, ForceFeedbackConfig, PilotProfile and
# the maps, with file:line: key errors, then the core's validate().
add_library(satyrr_hmi_core_config STATIC
  src/force_feedback_yaml.cpp
  src/force_plate_yaml.cpp
  src/hmi_config_yaml.cpp
  src/piecewise_mapping_yaml.cpp
  src/pilot_profile_yaml.cpp
  src/torso_geometry_yaml.cpp)
target_include_directories(satyrr_hmi_core_config PUBLIC include)
target_link_libraries(satyrr_hmi_core_config PUBLIC satyrr::hmi_core satyrr::config PRIVATE satyrr::warnings)
add_library(satyrr::hmi_core_config ALIAS satyrr_hmi_core_config)
