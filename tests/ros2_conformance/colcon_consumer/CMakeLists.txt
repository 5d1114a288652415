# A downstream package of satyrr_v2_msgs (tests/ros2_conformance/colcon_build_test.sh): finds
# it with find_package as any ROS 2 package does and links its C, C++ and introspection code.
cmake_minimum_required(VERSION 3.16)
project(satyrr_v2_msgs_consumer CXX)
find_package(ament_cmake REQUIRED)
find_package(satyrr_v2_msgs REQUIRED)
add_executable(consumer consumer.cpp)
target_compile_features(consumer PRIVATE cxx_std_17)
target_link_libraries(consumer ${satyrr_v2_msgs_TARGETS})
install(TARGETS consumer DESTINATION lib/${PROJECT_NAME})
ament_package()
