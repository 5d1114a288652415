# satyrr::config — YAML config files -> structs: ConfigSection (file:line: key errors, unknown
# keys refused, `--set key.path=value` overrides), validated(), and the `realtime:` section.
# The cores' parsers sit in their own config libraries beside each core.
add_library(satyrr_config STATIC src/config_reader.cpp src/config_file.cpp src/yaml_tree_check.cpp
                          src/realtime_config_yaml.cpp src/config_table_reader.cpp)
target_include_directories(satyrr_config PUBLIC include)
target_link_libraries(satyrr_config PUBLIC satyrr::common yaml-cpp PRIVATE satyrr::warnings)
add_library(satyrr::config ALIAS satyrr_config)
