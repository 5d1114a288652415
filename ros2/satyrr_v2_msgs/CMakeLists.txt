# The SATYRR wire's ROS 2 interface package (major 2). The msg/*.msg files here are the one
# source of truth of the wire: the agents' IDL is generated from them
# (tools/ros2_msg_to_dds_idl.py, cmake/SatyrrWireFlavour.cmake), and a ROS 2 workspace builds
# this package as any other (colcon build; DEPLOYMENT.md). Not part of the project's own build.
cmake_minimum_required(VERSION 3.16)
project(satyrr_v2_msgs)

find_package(ament_cmake REQUIRED)
find_package(rosidl_default_generators QUIET)
file(GLOB msg_files RELATIVE ${CMAKE_CURRENT_SOURCE_DIR} CONFIGURE_DEPENDS msg/*.msg)
list(SORT msg_files)
if(rosidl_default_generators_FOUND)
  rosidl_generate_interfaces(${PROJECT_NAME} ${msg_files})
else()
  # Debian 12 has rosidl's core and its C/C++ generators, not rosidl_default_generators (a
  # ROS distribution's metapackage): generate with those directly.
  find_package(rosidl_cmake REQUIRED)
  find_package(rosidl_generator_c REQUIRED)
  find_package(rosidl_generator_cpp REQUIRED)
  find_package(rosidl_typesupport_introspection_c REQUIRED)
  find_package(rosidl_typesupport_introspection_cpp REQUIRED)
  rosidl_generate_interfaces(${PROJECT_NAME} ${msg_files}
                             SKIP_INSTALL
                             LIBRARY_NAME ${PROJECT_NAME})
endif()
ament_export_dependencies(rosidl_default_runtime)
ament_package()
