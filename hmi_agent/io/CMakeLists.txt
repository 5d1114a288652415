# satyrr::hmi_io — HMI device backends: I/O-controller UDP client, joystick, simulated HMI.
add_library(satyrr_hmi_io STATIC
  src/iocontroller_protocol.cpp
  src/iocontroller_client.cpp
  src/joystick.cpp
  src/hmi_setup.cpp)
target_include_directories(satyrr_hmi_io PUBLIC include)
target_link_libraries(satyrr_hmi_io PUBLIC satyrr::hmi_core satyrr::hmi_sim PRIVATE satyrr::warnings)
add_library(satyrr::hmi_io ALIAS satyrr_hmi_io)
