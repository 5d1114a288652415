# satyrr::agent — what both agents' mains share: options, signals, loop thread, status line.
# No IDL: the wire-protocol part is satyrr::agent_wire below.
add_library(satyrr_agent STATIC src/agent_config.cpp src/recording_config.cpp src/dds_setup_thread.cpp src/loop_thread.cpp src/options.cpp
                                src/process.cpp src/status_line.cpp src/status_printer.cpp
                                src/systemd_notify.cpp src/status_loop.cpp src/security_gate.cpp)
target_include_directories(satyrr_agent PUBLIC include)
target_link_libraries(satyrr_agent PUBLIC satyrr::common satyrr::os satyrr::config satyrr::dds satyrr::link
                      satyrr::link_config yaml-cpp CLI11::CLI11 PRIVATE satyrr::warnings)
add_library(satyrr::agent ALIAS satyrr_agent)

# satyrr::agent_wire — the agents' shared code that sees the IDL types (LinkStats, the hello
# exchange, the wire report), once per wire flavour (cmake/SatyrrWireFlavour.cmake).
foreach(major IN LISTS SATYRR_WIRE_MAJORS)
  satyrr_wire_suffix(${major} sfx)
  add_library(satyrr_agent_wire${sfx} STATIC src/link_publishing.cpp src/hello_exchange.cpp src/wire_report.cpp
                                           src/passivity_wire.cpp)
  target_link_libraries(satyrr_agent_wire${sfx} PUBLIC satyrr::agent satyrr_idl${sfx} satyrr::hello_idl satyrr::peers
                        PRIVATE satyrr::warnings)
  target_compile_definitions(satyrr_agent_wire${sfx} PRIVATE SATYRR_SOFTWARE_VERSION="${PROJECT_VERSION}")
endforeach()
add_library(satyrr::agent_wire ALIAS satyrr_agent_wire)
