#pragma once
// deploy/experiments/*.yaml -> HarnessConfig, Course: every key validated (unknown keys and
// out-of-range values are config::ConfigError naming file, line and key); paths relative to
// the file's folder are made absolute.
#include <string>

#include "satyrr/experiment/course.hpp"
#include "satyrr/experiment/harness_config.hpp"

namespace satyrr::experiment {

HarnessConfig load_harness_config(const std::string& path);
Course load_course(const std::string& path);

}  // namespace satyrr::experiment
