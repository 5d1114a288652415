# satyrr::hmi_io — HMI device backends: I/O-controller UDP client, joystick, simulated HMI, and
# the devices file -> HmiSetup (the edge: sockets and device files through UniqueFd, YAML).
add_library(satyrr_hmi_io STATIC
  src/iocontroller_protocol.cpp
  src/iocontroller_client.cpp
  src/io_sequence_check.cpp
  src/joystick.cpp
  src/simulated_operator_device.cpp
  src/hmi_setup.cpp)
target_include_directories(satyrr_hmi_io PUBLIC include)
target_link_libraries(satyrr_hmi_io PUBLIC satyrr::hmi_core satyrr::hmi_devices satyrr::hmi_sim satyrr::hmi_core_config
                      satyrr::hmi_sim_config satyrr::os satyrr::link PRIVATE satyrr::warnings)
add_library(satyrr::hmi_io ALIAS satyrr_hmi_io)
