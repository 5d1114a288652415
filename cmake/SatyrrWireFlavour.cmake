# The wire protocol's version and the "flavours" of the build that speak it (idl/README.md).
#
# SATYRR_WIRE_MAJOR is the one place the protocol's major version is set. The wire's types are
# the ROS 2 interface package ros2/satyrr_v<major>_msgs (its msg/*.msg files are the one source
# of truth): their DDS names are ROS 2's, satyrr_v<major>_msgs::msg::dds_::<Type>_, so peers of
# different majors never match on DDS and ROS 2 nodes match ours natively. Any change of a
# type's layout bumps the major (this file, and the package folder renamed, one commit);
# satyrr_add_wire_idl() checks that the folder exists for this major.
# SATYRR_WIRE_MINOR is informational (carried in the hello topic): same major = compatible.
set(SATYRR_WIRE_MAJOR 2)
set(SATYRR_WIRE_MINOR 0)
set(SATYRR_WIRE_PACKAGE satyrr_v${SATYRR_WIRE_MAJOR}_msgs)
set(SATYRR_WIRE_MSG_DIR ${PROJECT_SOURCE_DIR}/ros2/${SATYRR_WIRE_PACKAGE}/msg)
if(NOT IS_DIRECTORY ${SATYRR_WIRE_MSG_DIR})
  message(FATAL_ERROR "SATYRR_WIRE_MAJOR ${SATYRR_WIRE_MAJOR}: no ROS 2 package ${SATYRR_WIRE_MSG_DIR} "
                      "(the package folder carries the major: rename it with the bump)")
endif()
# The wire's message names (the .msg stems, sorted): every user of the list reads it here.
file(GLOB satyrr_wire_msg_files RELATIVE ${SATYRR_WIRE_MSG_DIR} CONFIGURE_DEPENDS ${SATYRR_WIRE_MSG_DIR}/*.msg)
set(SATYRR_WIRE_MSGS)
foreach(f IN LISTS satyrr_wire_msg_files)
  string(REGEX REPLACE "\\.msg$" "" stem ${f})
  list(APPEND SATYRR_WIRE_MSGS ${stem})
endforeach()
list(SORT SATYRR_WIRE_MSGS)
# rosidl's parser (Debian's python3-rosidl) reads the .msg files; Debian's python3, not a
# pyenv one that has no rosidl.
find_program(SATYRR_SYSTEM_PYTHON3 python3 PATHS /usr/bin NO_DEFAULT_PATH REQUIRED)
set(SATYRR_MSG_TO_IDL ${PROJECT_SOURCE_DIR}/tools/ros2_msg_to_dds_idl.py)

# A second copy of both agents built with the major bumped (robot_agent_wire_v<N+1>,
# hmi_agent_wire_v<N+1>: the same sources, the IDL generated with module v<N+1>), for
# tests/wire_version. Never installed; not built without the tests (SATYRR_BUILD_TESTS OFF,
# deploy/build.sh's Release tree).
option(SATYRR_BUILD_WIRE_TEST_FLAVOUR "Build the agents a second time with the wire major bumped (tests)" ON)
math(EXPR SATYRR_WIRE_TEST_MAJOR "${SATYRR_WIRE_MAJOR} + 1")
set(SATYRR_WIRE_MAJORS ${SATYRR_WIRE_MAJOR})
if(SATYRR_BUILD_WIRE_TEST_FLAVOUR AND SATYRR_BUILD_TESTS)
  list(APPEND SATYRR_WIRE_MAJORS ${SATYRR_WIRE_TEST_MAJOR})
endif()

# One fastddsgen at a time inside this build (each run rewrites the files of included IDL).
set_property(GLOBAL APPEND PROPERTY JOB_POOLS satyrr_fastddsgen=1)

# satyrr_wire_suffix(<major> <out_var>): the suffix of a flavour's target names: "" for
# SATYRR_WIRE_MAJOR (robot_agent, satyrr_idl, ...), "_wire_v<major>" for another one
# (robot_agent_wire_v2, satyrr_idl_wire_v2, ...). Every target that includes a generated
# satyrr_msgs/ header exists once per flavour, named with this suffix.
function(satyrr_wire_suffix major out_var)
  if(major EQUAL SATYRR_WIRE_MAJOR)
    set(${out_var} "" PARENT_SCOPE)
  else()
    set(${out_var} "_wire_v${major}" PARENT_SCOPE)
  endif()
endfunction()

# satyrr_fastddsgen(TARGET <lib> GEN_DIR <dir> INCLUDE_DIR <dir> FILES <idl>... STEMS <stem>...)
# A static library of the fastddsgen code of FILES (one run for all, so an included file is
# never written by two commands at once), headers under GEN_DIR, generated code compiled
# without our warnings.
function(satyrr_fastddsgen)
  cmake_parse_arguments(G "" "TARGET;GEN_DIR;INCLUDE_DIR" "FILES;STEMS" ${ARGN})
  find_program(FASTDDSGEN fastddsgen REQUIRED)
  set(gen_sources)
  foreach(stem IN LISTS G_STEMS)
    list(APPEND gen_sources ${G_GEN_DIR}/${stem}.h ${G_GEN_DIR}/${stem}.cxx
                            ${G_GEN_DIR}/${stem}PubSubTypes.h ${G_GEN_DIR}/${stem}PubSubTypes.cxx)
  endforeach()
  add_custom_command(
    OUTPUT ${gen_sources}
    COMMAND ${CMAKE_COMMAND} -E make_directory ${G_GEN_DIR}
    COMMAND ${FASTDDSGEN} -replace -I ${G_INCLUDE_DIR} -d ${G_GEN_DIR} ${G_FILES}
    DEPENDS ${G_FILES}
    COMMENT "fastddsgen: generating DDS types (${G_TARGET})"
    JOB_POOL satyrr_fastddsgen
    VERBATIM)
  add_library(${G_TARGET} STATIC ${gen_sources})
  target_link_libraries(${G_TARGET} PUBLIC fastrtps fastcdr)
  set_target_properties(${G_TARGET} PROPERTIES POSITION_INDEPENDENT_CODE ON)
endfunction()

# satyrr_add_wire_idl(MAJOR <n> TARGET <lib>)
# The wire's types for major <n>: every .msg of ros2/satyrr_v<SATYRR_WIRE_MAJOR>_msgs, read by
# rosidl's parser as package satyrr_v<n>_msgs (tools/ros2_msg_to_dds_idl.py, at configure time:
# the IDL of ROS 2's DDS form, <build>/idl/wire_v<n>/idl/<Type>.idl, also what the CycloneDDS
# client and the recorder's embedded definitions read), compiled by fastddsgen into <lib>, and
# a header satyrr_msgs/wire.hpp is generated:
#   namespace satyrr::wire { using RobotState = satyrr_v<n>_msgs::msg::dds_::RobotState_; ...
#     the constants of every message; kWireMajor = <n>; kWireMinor; kWirePackage }
# C++ code names the types satyrr::wire::X and their constants satyrr::wire::NAME, never the
# versioned package.
function(satyrr_add_wire_idl)
  cmake_parse_arguments(W "" "MAJOR;TARGET" "" ${ARGN})
  set(package satyrr_v${W_MAJOR}_msgs)
  set(root ${CMAKE_CURRENT_BINARY_DIR}/wire_v${W_MAJOR})
  set(idl_dir ${root}/idl)
  set(gen_dir ${root}/gen/satyrr_msgs)
  file(MAKE_DIRECTORY ${idl_dir} ${gen_dir})
  set(msgs)
  set(copies)
  foreach(stem IN LISTS SATYRR_WIRE_MSGS)
    list(APPEND msgs ${SATYRR_WIRE_MSG_DIR}/${stem}.msg)
    list(APPEND copies ${idl_dir}/${stem}.idl)
  endforeach()
  set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${msgs} ${SATYRR_MSG_TO_IDL})
  execute_process(COMMAND ${SATYRR_SYSTEM_PYTHON3} ${SATYRR_MSG_TO_IDL} ${package} ${idl_dir} ${msgs}
                  RESULT_VARIABLE rc ERROR_VARIABLE err)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "ros2_msg_to_dds_idl (${package}): ${err}")
  endif()
  satyrr_fastddsgen(TARGET ${W_TARGET} GEN_DIR ${gen_dir} INCLUDE_DIR ${idl_dir} FILES ${copies}
                    STEMS ${SATYRR_WIRE_MSGS})
  set(includes "")
  set(aliases "")
  foreach(stem IN LISTS SATYRR_WIRE_MSGS)
    string(APPEND includes "#include <satyrr_msgs/${stem}.h>\n#include <satyrr_msgs/${stem}PubSubTypes.h>\n")
    string(APPEND aliases "using ${stem} = ::${package}::msg::dds_::${stem}_;\n"
                          "using ${stem}PubSubType = ::${package}::msg::dds_::${stem}_PubSubType;\n")
    file(READ ${SATYRR_WIRE_MSG_DIR}/${stem}.msg text)
    if(text MATCHES "(^|\n)[a-z0-9_]+ [A-Z][A-Z0-9_]*=")
      string(APPEND aliases "using namespace ::${package}::msg::dds_::${stem}_Constants;\n")
    endif()
  endforeach()
  file(CONFIGURE OUTPUT ${gen_dir}/wire.hpp CONTENT [=[
#pragma once
// Generated by cmake/SatyrrWireFlavour.cmake (satyrr_add_wire_idl): the wire protocol this
// build speaks, the types of ROS 2 package @package@ in their DDS form
// ("@package@::msg::dds_::TeleopCommand_"). Code names them satyrr::wire::X and their
// constants satyrr::wire::NAME (constants of every message; their names never clash).
@includes@
#include <cstdint>

namespace satyrr::wire {
@aliases@}  // namespace satyrr::wire

namespace satyrr {
inline constexpr std::uint32_t kWireMajor = @W_MAJOR@;
inline constexpr std::uint32_t kWireMinor = @SATYRR_WIRE_MINOR@;
// The ROS 2 interface package of the wire's types ("satyrr_v@W_MAJOR@_msgs").
inline constexpr const char* kWirePackage = "@package@";
}  // namespace satyrr
]=] @ONLY)
  target_include_directories(${W_TARGET} SYSTEM PUBLIC ${root}/gen)
endfunction()
