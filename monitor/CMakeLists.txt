# satyrr_monitor: the live web monitor (a subscribe-only DDS participant serving a page).
add_subdirectory(core)

find_package(PkgConfig REQUIRED)
pkg_check_modules(CPP_HTTPLIB REQUIRED IMPORTED_TARGET cpp-httplib)

# The page, built into the binary (monitor/web/index.html as a raw string literal).
file(READ ${CMAKE_CURRENT_SOURCE_DIR}/web/index.html SATYRR_MONITOR_PAGE)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/web/index.html)
configure_file(app/monitor_page.cpp.in ${CMAKE_CURRENT_BINARY_DIR}/monitor_page.cpp @ONLY)

# The DDS edge and the server, as a library the tests link too.
add_library(satyrr_monitor_app STATIC app/monitor_config.cpp app/monitor_dds_edge.cpp app/monitor_server.cpp
                                      ${CMAKE_CURRENT_BINARY_DIR}/monitor_page.cpp)
target_include_directories(satyrr_monitor_app PUBLIC app)
target_link_libraries(satyrr_monitor_app PUBLIC satyrr::monitor_core satyrr::dds satyrr::config satyrr::idl
                      PRIVATE satyrr::agent satyrr::msg_names PkgConfig::CPP_HTTPLIB Threads::Threads satyrr::warnings)

add_executable(satyrr_monitor app/main.cpp)
target_link_libraries(satyrr_monitor PRIVATE satyrr_monitor_app satyrr::agent satyrr::os CLI11::CLI11 satyrr::warnings)
