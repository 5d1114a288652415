#pragma once
// DDS settings of an agent. QoS lives in Fast DDS XML profiles (deploy/dds/*.xml); the YAML
// config picks a profile and may override only the peers' addresses and the network
// interface of it (plus a test-only loss injection that no production config sets).
#include <string>
#include <vector>

#include "satyrr/common/config_reader.hpp"
#include "satyrr/dds/security_config.hpp"
#include "satyrr/topics/topic.hpp"

namespace satyrr::dds {

struct DdsConfig {
  std::string profiles_file;  // absolute, resolved against the config file's folder
  std::string participant_profile = "satyrr_loopback";
  int domain_id = 0;
  // The robot this agent is (robot_agent) or drives (hmi_agent), or whose topics a monitor,
  // recorder or replay uses: every topic of a robot lives under its name (idl/topics.tsv,
  // {robot}). A ROS 2 name token (satyrr::topics::valid_robot_name).
  std::string robot_name{topics::kDefaultRobotName};
  std::vector<std::string> initial_peers;  // IPv4 addresses of the peer host(s); empty: profile's
  std::string interface_address;           // local IPv4 address to bind; empty: profile's
  // Test only: Fast DDS's test_UDPv4Transport drops this percentage of DATA messages that
  // this participant sends (replaces the profile's transports with UDPv4).
  double test_drop_data_percent = 0.0;
  // DDS Security (the config's top-level `security:` section, not part of `dds:`).
  SecurityConfig security;
};

// `config_dir` is the folder of the YAML file, for relative profile paths.
DdsConfig parse_dds_config(config::ConfigSection s, const std::string& config_dir);

}  // namespace satyrr::dds
