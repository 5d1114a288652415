# Warnings for our own targets only (generated IDL code is compiled without -Werror).
add_library(satyrr_warnings INTERFACE)
target_compile_options(satyrr_warnings INTERFACE -Wall -Wextra -Werror -Wshadow -Wnon-virtual-dtor
                                                 -Wold-style-cast -Wcast-align -Wunused -Woverloaded-virtual
                                                 -Wconversion -Wno-sign-conversion -Wdouble-promotion)
add_library(satyrr::warnings ALIAS satyrr_warnings)
