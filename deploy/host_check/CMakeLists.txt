# satyrr_host_check: pure judgements (library, unit-tested) + probes and CLI (the program).
add_library(satyrr_host_check_core STATIC src/check_result.cpp src/checks.cpp src/clock_sync.cpp
                                          src/jitter_stats.cpp)
target_include_directories(satyrr_host_check_core PUBLIC include)
target_link_libraries(satyrr_host_check_core PRIVATE satyrr::warnings)
add_library(satyrr::host_check_core ALIAS satyrr_host_check_core)

add_executable(satyrr_host_check src/main.cpp src/host_probes.cpp)
target_link_libraries(satyrr_host_check PRIVATE satyrr::host_check_core CLI11::CLI11 Threads::Threads
                                                satyrr::warnings)
