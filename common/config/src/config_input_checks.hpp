#pragma once
// Private to satyrr::config: the hostile-input checks of ConfigSection's loaders.
#include <yaml-cpp/yaml.h>

#include <string>

namespace satyrr::config::detail {

// The whole file, refused (ConfigError) unless it is a regular file of at most
// kMaxConfigFileBytes: a device, a FIFO or a directory is refused before anything is read,
// and a file that grows while it is read is refused at the limit.
std::string read_config_file(const std::string& path);

// Refuses (ConfigError at the offending line) a duplicate or non-scalar key, a tree nested
// deeper than 64 levels or of more than 1e6 values (aliases); `path` prefixes the keys.
void check_tree(const YAML::Node& root, const std::string& file, const std::string& path);

}  // namespace satyrr::config::detail
