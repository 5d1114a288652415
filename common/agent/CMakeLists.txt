# satyrr::agent — what both agents' mains share: options, signals, loop thread, status line.
add_library(satyrr_agent STATIC src/agent_config.cpp src/dds_setup_thread.cpp src/loop_thread.cpp src/options.cpp
                                src/process.cpp src/status_printer.cpp src/link_publishing.cpp
                                src/systemd_notify.cpp src/status_loop.cpp)
target_include_directories(satyrr_agent PUBLIC include)
target_link_libraries(satyrr_agent PUBLIC satyrr::common satyrr::os satyrr::config satyrr::dds satyrr::link
                      satyrr::link_config satyrr::idl yaml-cpp CLI11::CLI11 PRIVATE satyrr::warnings)
add_library(satyrr::agent ALIAS satyrr_agent)
