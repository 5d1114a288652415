# IDL types are generated at build time with fastddsgen into the build tree; nothing
# generated is committed (cmake/SatyrrWireFlavour.cmake).
#
# The versioned types (module satyrr::msg::v<SATYRR_WIRE_MAJOR>): one library per wire
# flavour, satyrr_idl (satyrr::idl) for this build's major and satyrr_idl_wire_v<N> for the
# test flavour, each with its satyrr_msgs/wire.hpp.
foreach(major IN LISTS SATYRR_WIRE_MAJORS)
  satyrr_wire_suffix(${major} sfx)
  satyrr_add_wire_idl(MAJOR ${major} TARGET satyrr_idl${sfx})
endforeach()
add_library(satyrr::idl ALIAS satyrr_idl)

# The hello topic's type (module satyrr::hello): never versioned and never changed, so
# agents of every major read each other's hello (satyrr/hello/...).
satyrr_fastddsgen(TARGET satyrr_hello_idl GEN_DIR ${CMAKE_CURRENT_BINARY_DIR}/hello/gen/satyrr_hello
                  INCLUDE_DIR ${CMAKE_CURRENT_SOURCE_DIR} FILES ${CMAKE_CURRENT_SOURCE_DIR}/Hello.idl STEMS Hello)
target_include_directories(satyrr_hello_idl SYSTEM PUBLIC ${CMAKE_CURRENT_BINARY_DIR}/hello/gen)
add_library(satyrr::hello_idl ALIAS satyrr_hello_idl)
