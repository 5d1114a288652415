# satyrr::msg_names — the names of the wire enums' values (idl/), for status lines and
# summaries on either side of the link.
add_library(satyrr_msg_names STATIC src/msg_names.cpp)
target_include_directories(satyrr_msg_names PUBLIC include)
target_link_libraries(satyrr_msg_names PUBLIC satyrr::idl PRIVATE satyrr::warnings)
add_library(satyrr::msg_names ALIAS satyrr_msg_names)
