# satyrr::hmi_loop — the operator side's loop step (HmiLoop: link timeout and stop, arming,
# scripted input, devices -> HmiPipeline -> actuator forces), DDS-free and clock-free, with its
# plain inputs (RobotStateSample), the scripted profile and the simulated operator who drives
# to a mark as an HmiDevice decorator.
add_library(satyrr_hmi_loop STATIC
  src/hmi_loop.cpp
  src/scripted_profile.cpp
  src/operator_model.cpp
  src/simulated_operator_device.cpp)
target_include_directories(satyrr_hmi_loop PUBLIC include)
target_link_libraries(satyrr_hmi_loop PUBLIC satyrr::hmi_core satyrr::hmi_io satyrr::hmi_sim satyrr::common
                      PRIVATE satyrr::warnings)
add_library(satyrr::hmi_loop ALIAS satyrr_hmi_loop)
