#include "satyrr/experiment/experiment_config_yaml.hpp"

#include <filesystem>

#include "satyrr/common/config_reader.hpp"
#include "satyrr/common/config_table_reader.hpp"

namespace satyrr::experiment {

using config::ConfigSection;

namespace {

std::string relative_to(const std::string& file, const std::string& p) {
  if (p.empty() || std::filesystem::path(p).is_absolute()) return p;
  return std::filesystem::absolute(std::filesystem::path(file).parent_path() / p)
      .lexically_normal()
      .string();
}

}  // namespace

HarnessConfig load_harness_config(const std::string& path) {
  ConfigSection root = ConfigSection::load_file(path);
  HarnessConfig c;
  config::read_table(root, c);
  for (std::string* p : {&c.robot_config, &c.hmi_config, &c.pilot_a_profile, &c.pilot_b_profile,
                         &c.course_straight, &c.course_cone}) {
    *p = relative_to(path, *p);
  }
  return config::validated(root, c);
}

Course load_course(const std::string& path) {
  ConfigSection root = ConfigSection::load_file(path);
  Course c;
  config::read_table(root, c);
  return config::validated(root, c);
}

}  // namespace satyrr::experiment
