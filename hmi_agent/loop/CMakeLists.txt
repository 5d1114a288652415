# satyrr::hmi_loop — the operator side's loop step (HmiLoop: link timeout and stop, arming,
# scripted input, devices -> HmiPipeline -> actuator forces), DDS-free and clock-free, with its
# plain inputs (RobotStateSample) and the scripted profile. A pure core (tests/architecture):
# it knows the devices by their interfaces (satyrr::hmi_devices) only; the backends (and the
# simulated operator who drives to a mark, an HmiDevice decorator) are in io/, the YAML in
# config/.
add_library(satyrr_hmi_loop STATIC
  src/hmi_loop.cpp
  src/scripted_profile.cpp)
target_include_directories(satyrr_hmi_loop PUBLIC include)
target_link_libraries(satyrr_hmi_loop PUBLIC satyrr::hmi_core satyrr::hmi_devices satyrr::common
                      PRIVATE satyrr::warnings)
add_library(satyrr::hmi_loop ALIAS satyrr_hmi_loop)
add_subdirectory(config)
