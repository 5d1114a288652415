# The SATYRR wire's ROS 2 interface package (major 2). The msg/*.msg files here are the one
# source of truth of the wire: the agents' IDL is generated from them
# (tools/ros2_msg_to_dds_idl.py, cmake/SatyrrWireFlavour.cmake), and a ROS 2 workspace builds
# this package as any other (colcon build; DEPLOYMENT.md). Not part of the project's own build;
# tests/ros2_conformance builds it with colcon (Debian's ament and rosidl) and a package that
# uses it.
cmake_minimum_required(VERSION 3.16)
project(satyrr_v2_msgs)

find_package(ament_cmake REQUIRED)
find_package(rosidl_default_generators QUIET)
file(GLOB msg_files RELATIVE ${CMAKE_CURRENT_SOURCE_DIR} CONFIGURE_DEPENDS msg/*.msg)
list(SORT msg_files)
if(rosidl_default_generators_FOUND)
  # A ROS 2 distribution: every typesupport it has (Fast DDS, CycloneDDS, introspection).
  rosidl_generate_interfaces(${PROJECT_NAME} ${msg_files})
  ament_export_dependencies(rosidl_default_runtime)
else()
  # Debian 12 has rosidl's core, its C/C++ generators and the introspection typesupports,
  # not rosidl_default_generators / rosidl_default_runtime (a ROS distribution's
  # metapackages): generate with those directly. rosidl_generate_interfaces finds the
  # generators and typesupports by the ament extension points the found packages register,
  # installs the headers, libraries and CMake config, and exports the runtime packages
  # rosidl_runtime_c/cpp. The exported typesupport targets link the introspection packages'
  # own targets, which rosidl_default_runtime would bring in a ROS distribution: exported
  # here, so a downstream find_package(satyrr_v2_msgs) finds them (and nothing Debian lacks).
  find_package(rosidl_cmake REQUIRED)
  find_package(rosidl_generator_c REQUIRED)
  find_package(rosidl_generator_cpp REQUIRED)
  find_package(rosidl_typesupport_introspection_c REQUIRED)
  find_package(rosidl_typesupport_introspection_cpp REQUIRED)
  rosidl_generate_interfaces(${PROJECT_NAME} ${msg_files})
  ament_export_dependencies(rosidl_typesupport_introspection_c rosidl_typesupport_introspection_cpp)
endif()
ament_package()
