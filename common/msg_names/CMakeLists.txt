# satyrr::msg_names — the names of the wire enums' values (idl/), for status lines and
# summaries on either side of the link. Once per wire flavour (cmake/SatyrrWireFlavour.cmake).
foreach(major IN LISTS SATYRR_WIRE_MAJORS)
  satyrr_wire_suffix(${major} sfx)
  add_library(satyrr_msg_names${sfx} STATIC src/msg_names.cpp)
  target_include_directories(satyrr_msg_names${sfx} PUBLIC include)
  target_link_libraries(satyrr_msg_names${sfx} PUBLIC satyrr_idl${sfx} PRIVATE satyrr::warnings)
endforeach()
add_library(satyrr::msg_names ALIAS satyrr_msg_names)
