# satyrr_config_example: the commented example YAML of each shipped config file, generated
# from the config structs' field tables (satyrr/common/config_fields.hpp). The library is
# what the tool prints, shared with tests/config_tables (the shipped files' keys vs the tables').
add_library(satyrr_config_examples STATIC src/config_examples.cpp)
target_include_directories(satyrr_config_examples PUBLIC include)
target_link_libraries(satyrr_config_examples PUBLIC satyrr::common
                      PRIVATE satyrr::robot_safety satyrr::robot_control satyrr::robot_sim
                              satyrr::robot_sim_io satyrr::robot_io
                              satyrr::experiment_core
                              satyrr::hmi_core satyrr::link
                              satyrr::agent
                              satyrr::warnings)
add_library(satyrr::config_examples ALIAS satyrr_config_examples)

add_executable(satyrr_config_example src/main.cpp)
target_link_libraries(satyrr_config_example PRIVATE satyrr::config_examples satyrr::warnings)
