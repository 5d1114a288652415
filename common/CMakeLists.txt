# satyrr::common — the pure part: value types and lock-free primitives the cores share
# (histogram, latest slot, SPSC ring, teleop set-point, writer id, ranges and the field
# checks of the configs' validate(), the real-time settings struct). No yaml-cpp, no threads,
# no clocks, no system calls:
#   satyrr::config (common/config): the YAML config reader and `--set` overrides (yaml-cpp);
#   satyrr::os (common/os): clocks, the loop timer, SCHED_FIFO/mlockall, UniqueFd (pthread).
# No DDS in any of them: satyrr::dds (common/dds) wraps Fast DDS for the agents.
add_library(satyrr_common STATIC
  src/config_example.cpp
  src/field_check.cpp
  src/histogram.cpp
  src/passivity_port.cpp
  src/range.cpp
  src/realtime_config.cpp)
target_include_directories(satyrr_common PUBLIC include)
target_link_libraries(satyrr_common PRIVATE satyrr::warnings)
add_library(satyrr::common ALIAS satyrr_common)
add_subdirectory(config)
add_subdirectory(os)
add_subdirectory(topics)
add_subdirectory(dds)
add_subdirectory(link)
add_subdirectory(peers)
add_subdirectory(agent)
add_subdirectory(msg_names)
