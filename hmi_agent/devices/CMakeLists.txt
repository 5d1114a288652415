# satyrr::hmi_devices — the HMI's device interfaces (the HMI hardware, the joystick), as
# robot_agent/devices holds the robot's: what HmiLoop depends on. The backends (I/O
# controller over UDP, the Linux joystick, the simulated HMI) are in io/.
add_library(satyrr_hmi_devices INTERFACE)
target_include_directories(satyrr_hmi_devices INTERFACE include)
target_link_libraries(satyrr_hmi_devices INTERFACE satyrr::hmi_core)
add_library(satyrr::hmi_devices ALIAS satyrr_hmi_devices)
