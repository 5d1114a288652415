# Warnings for our own targets only (generated IDL code is compiled without -Werror).
# Three are C++-only and apply to C++ sources; C sources (tests/interop's CycloneDDS client)
# get the others.
#
# SATYRR_WARNINGS_AS_ERRORS adds -Werror. It is OFF for a plain `cmake` configure, so a
# user's Release, Debug or RelWithDebInfo build never fails on a new compiler's false
# positive (the warning is still printed); deploy/build.sh — the build of developers, of
# the README's test command and of CI — turns it ON for every tree it builds.
option(SATYRR_WARNINGS_AS_ERRORS "Treat compiler warnings in SATYRR's own code as errors" OFF)
set(_cxx_only "$<COMPILE_LANGUAGE:CXX>")
add_library(satyrr_warnings INTERFACE)
target_compile_options(satyrr_warnings INTERFACE -Wall -Wextra $<$<BOOL:${SATYRR_WARNINGS_AS_ERRORS}>:-Werror>
                                                 -Wshadow $<${_cxx_only}:-Wnon-virtual-dtor>
                                                 $<${_cxx_only}:-Wold-style-cast> -Wcast-align -Wunused
                                                 $<${_cxx_only}:-Woverloaded-virtual> -Wconversion -Wno-sign-conversion
                                                 -Wdouble-promotion)
add_library(satyrr::warnings ALIAS satyrr_warnings)
