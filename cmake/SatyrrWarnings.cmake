# Warnings for our own targets only (generated IDL code is compiled without -Werror).
# Three are C++-only and apply to C++ sources; C sources (tests/interop's CycloneDDS client)
# get the others.
#
# SATYRR_WARNINGS_AS_ERRORS adds -Werror. It is OFF for a plain `cmake` configure, so a
# user's Release, Debug or RelWithDebInfo build never fails on a new compiler's false
# positive (the warning is still printed); `deploy/build.sh --werror` (the README's test
# command, CI) turns it ON for build-release/ and checks build/ by its warning logs (below).
option(SATYRR_WARNINGS_AS_ERRORS "Treat compiler warnings in SATYRR's own code as errors" OFF)

# Every compile runs through cmake/satyrr-warning-log, which keeps the output of a compile
# that warned beside its object (OBJECT.warnings). `deploy/build.sh --werror` refuses a tree
# that holds one, so build/ needs no -Werror of its own: the demo and the test command share
# it and it compiles once. A launcher the user gave (ccache) runs after it.
option(SATYRR_WARNING_LOG "Keep each compile's warnings beside its object (OBJECT.warnings)" ON)
if(SATYRR_WARNING_LOG)
  foreach(lang CXX C)
    set(CMAKE_${lang}_COMPILER_LAUNCHER ${PROJECT_SOURCE_DIR}/cmake/satyrr-warning-log
                                        ${CMAKE_${lang}_COMPILER_LAUNCHER})
  endforeach()
endif()
set(_cxx_only "$<COMPILE_LANGUAGE:CXX>")
add_library(satyrr_warnings INTERFACE)
target_compile_options(satyrr_warnings INTERFACE -Wall -Wextra $<$<BOOL:${SATYRR_WARNINGS_AS_ERRORS}>:-Werror>
                                                 -Wshadow $<${_cxx_only}:-Wnon-virtual-dtor>
                                                 $<${_cxx_only}:-Wold-style-cast> -Wcast-align -Wunused
                                                 $<${_cxx_only}:-Woverloaded-virtual> -Wconversion -Wno-sign-conversion
                                                 -Wdouble-promotion)
add_library(satyrr::warnings ALIAS satyrr_warnings)
