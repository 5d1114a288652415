cmake_minimum_required(VERSION 3.25)
project(satyrr_teleop VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE RelWithDebInfo CACHE STRING "Build type" FORCE)
endif()

find_package(fastcdr REQUIRED)
find_package(fastrtps 2.9 REQUIRED)
find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(yaml-cpp REQUIRED)
find_package(CLI11 REQUIRED)
find_package(Threads REQUIRED)

# OFF: only what ships (libraries, agents, tools) — deploy/build.sh's Release tree.
option(SATYRR_BUILD_TESTS "Build the tests (tests/) and the benchmarks (bench/)" ON)

include(cmake/SatyrrWarnings.cmake)
if(SATYRR_BUILD_TESTS)
  include(cmake/SatyrrTesting.cmake)
endif()
include(cmake/SatyrrWireFlavour.cmake)

enable_testing()

add_subdirectory(idl)
add_subdirectory(common)
add_subdirectory(robot_agent)
add_subdirectory(hmi_agent)
if(SATYRR_BUILD_TESTS)
  add_subdirectory(tests)
  add_subdirectory(bench)
endif()
add_subdirectory(deploy)
include(deploy/packaging/SatyrrPackaging.cmake)
