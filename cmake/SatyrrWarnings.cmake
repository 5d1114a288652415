# Warnings for our own targets only (generated IDL code is compiled without -Werror).
# Three are C++-only and apply to C++ sources; C sources (tests/interop's CycloneDDS client)
# get the others.
set(_cxx_only "$<COMPILE_LANGUAGE:CXX>")
add_library(satyrr_warnings INTERFACE)
target_compile_options(satyrr_warnings INTERFACE -Wall -Wextra -Werror -Wshadow $<${_cxx_only}:-Wnon-virtual-dtor>
                                                 $<${_cxx_only}:-Wold-style-cast> -Wcast-align -Wunused
                                                 $<${_cxx_only}:-Woverloaded-virtual> -Wconversion -Wno-sign-conversion
                                                 -Wdouble-promotion)
add_library(satyrr::warnings ALIAS satyrr_warnings)
