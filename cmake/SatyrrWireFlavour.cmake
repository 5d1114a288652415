# The wire protocol's version and the "flavours" of the build that speak it (idl/README.md).
#
# SATYRR_WIRE_MAJOR is the one place the protocol's major version is set: it is part of every
# versioned type's scoped name (IDL module satyrr::msg::v<major>), so peers of different
# majors never match on DDS. The idl/*.idl files spell the same major (idlc compiles them
# as they are for tests/interop); satyrr_add_wire_idl() checks that they agree. Any change
# of a versioned type's layout bumps the major (both here and in idl/, one commit).
# SATYRR_WIRE_MINOR is informational (carried in the hello topic): same major = compatible.
set(SATYRR_WIRE_MAJOR 1)
set(SATYRR_WIRE_MINOR 1)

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

# satyrr_add_wire_idl(MAJOR <n> TARGET <lib> SOURCE_DIR <idl dir> STEMS <stem>...)
# The versioned IDL set for wire major <n>: each <stem>.idl of SOURCE_DIR (module
# satyrr::msg::v<SATYRR_WIRE_MAJOR>) is copied into the build tree with its module renamed
# v<n>, compiled by fastddsgen into <lib>, and a header satyrr_msgs/wire.hpp is generated:
#   namespace satyrr { namespace wire = msg::v<n>; kWireMajor = <n>; kWireMinor }
# C++ code names the types satyrr::wire::X, never the versioned module.
function(satyrr_add_wire_idl)
  cmake_parse_arguments(W "" "MAJOR;TARGET;SOURCE_DIR" "STEMS" ${ARGN})
  set(root ${CMAKE_CURRENT_BINARY_DIR}/wire_v${W_MAJOR})
  set(idl_dir ${root}/idl)
  set(gen_dir ${root}/gen/satyrr_msgs)
  file(MAKE_DIRECTORY ${idl_dir} ${gen_dir})
  set(copies)
  foreach(stem IN LISTS W_STEMS)
    set(src ${W_SOURCE_DIR}/${stem}.idl)
    set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${src})
    file(READ ${src} text)
    string(REGEX MATCHALL "module v[0-9]+[ \t\r\n]*{" modules "${text}")
    list(LENGTH modules n_modules)
    if(NOT n_modules EQUAL 1 OR NOT modules MATCHES "^module v${SATYRR_WIRE_MAJOR}[ \t\r\n]*{$")
      message(FATAL_ERROR "${src}: expected exactly one `module v${SATYRR_WIRE_MAJOR} {` (SATYRR_WIRE_MAJOR, "
                          "cmake/SatyrrWireFlavour.cmake), found: ${modules}")
    endif()
    string(REGEX REPLACE "module v${SATYRR_WIRE_MAJOR}([ \t\r\n]*{)" "module v${W_MAJOR}\\1" text "${text}")
    # Written only when it changes, so fastddsgen does not rerun at every configure.
    set(copy ${idl_dir}/${stem}.idl)
    set(old "")
    if(EXISTS ${copy})
      file(READ ${copy} old)
    endif()
    if(NOT old STREQUAL text)
      file(WRITE ${copy} "${text}")
    endif()
    list(APPEND copies ${copy})
  endforeach()
  satyrr_fastddsgen(TARGET ${W_TARGET} GEN_DIR ${gen_dir} INCLUDE_DIR ${idl_dir} FILES ${copies} STEMS ${W_STEMS})
  file(CONFIGURE OUTPUT ${gen_dir}/wire.hpp CONTENT [=[
#pragma once
// Generated by cmake/SatyrrWireFlavour.cmake (satyrr_add_wire_idl): the wire protocol this
// build speaks. Code names the versioned IDL types satyrr::wire::X; the major is part of
// their DDS type names ("satyrr::msg::v@W_MAJOR@::TeleopCommand"), so peers of other
// majors never match.
#include <satyrr_msgs/Common.h>

#include <cstdint>

namespace satyrr {
namespace wire = msg::v@W_MAJOR@;
inline constexpr std::uint32_t kWireMajor = @W_MAJOR@;
inline constexpr std::uint32_t kWireMinor = @SATYRR_WIRE_MINOR@;
}  // namespace satyrr
]=] @ONLY)
  target_include_directories(${W_TARGET} SYSTEM PUBLIC ${root}/gen)
endfunction()
