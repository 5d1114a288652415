#include "satyrr/dds/dds_config.hpp"

#include <arpa/inet.h>

#include <filesystem>

#include "satyrr/topics/topic.hpp"

namespace satyrr::dds {
namespace {

bool is_ipv4(const std::string& s) {
  in_addr a{};
  return inet_pton(AF_INET, s.c_str(), &a) == 1;
}

}  // namespace

DdsConfig parse_dds_config(config::ConfigSection s, const std::string& config_dir) {
  DdsConfig c;
  c.domain_id = static_cast<int>(s.integer("domain_id", c.domain_id, 0, 232));
  c.robot_name = s.string("robot_name", c.robot_name);
  if (!topics::valid_robot_name(c.robot_name)) {
    s.fail("robot_name", "'" + c.robot_name +
                             "' is not a ROS 2 name token ([a-z][a-z0-9_]*, no '__', no "
                             "trailing '_', at most 64 characters)");
  }
  // Default: the layout of deploy/ and of the installed /etc/satyrr/.
  const std::string file = s.string("profiles_file", "../dds/satyrr_profiles.xml");
  std::filesystem::path p(file);
  if (p.is_relative()) p = std::filesystem::path(config_dir) / p;
  c.profiles_file = p.lexically_normal().string();
  if (!std::filesystem::exists(c.profiles_file)) {
    s.fail("profiles_file", "no such file: " + c.profiles_file);
  }
  c.participant_profile = s.string("participant_profile", c.participant_profile);
  c.initial_peers = s.strings("initial_peers", {});
  for (const auto& peer : c.initial_peers) {
    if (!is_ipv4(peer)) s.fail("initial_peers", "'" + peer + "' is not an IPv4 address");
  }
  c.interface_address = s.string("interface_address", "");
  if (!c.interface_address.empty() && !is_ipv4(c.interface_address)) {
    s.fail("interface_address", "'" + c.interface_address + "' is not an IPv4 address");
  }
  c.test_drop_data_percent =
      s.number("test_drop_data_percent", 0.0, config::Range::closed(0.0, 100.0));
  s.finish();
  return c;
}

}  // namespace satyrr::dds
