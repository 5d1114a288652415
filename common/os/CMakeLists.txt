# satyrr::os — the OS and real-time side: CLOCK_MONOTONIC / CLOCK_REALTIME reads, the
# periodic loop timer, SCHED_FIFO / CPU affinity / mlockall / RLIMIT_RTTIME for the loop
# thread, and UniqueFd (the one RAII file descriptor). For the edges; no core links it.
add_library(satyrr_os STATIC src/loop_timer.cpp src/realtime.cpp)
target_include_directories(satyrr_os PUBLIC include)
target_link_libraries(satyrr_os PUBLIC satyrr::common Threads::Threads PRIVATE satyrr::warnings)
add_library(satyrr::os ALIAS satyrr_os)
