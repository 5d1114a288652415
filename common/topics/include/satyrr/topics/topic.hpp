#pragma once
// One DDS topic of the project, as the topic table (idl/topics.tsv) states it: its name, its
// type, the QoS profiles of its endpoints (deploy/dds/satyrr_profiles.xml), its DDS Security
// protection and the roles that write and read it. The rows are generated from the table into
// satyrr/topics/topic_table.hpp (satyrr::topics::kTeleopCommand, ..., kAll): no topic name is
// written anywhere else.
#include <cstdint>
#include <string>
#include <string_view>

namespace satyrr::topics {

// The roles of the PKI (deploy/security/satyrr-pki) and of the programs that hold them.
enum Role : std::uint32_t {
  kRoleRobot = 1U << 0,     // robot_agent
  kRoleHmi = 1U << 1,       // hmi_agent
  kRoleReplay = 1U << 2,    // satyrr_bag replay (an operator session of its own identity)
  kRoleMonitor = 1U << 3,   // satyrr_monitor (subscribe-only)
  kRoleRecorder = 1U << 4,  // satyrr_record (subscribe-only)
};

// The governance's metadata and data protection of the topic.
enum class Protection : std::uint8_t { kSign, kEncrypt };

// Which module holds the type: the versioned wire (ROS 2 package satyrr_v<major>_msgs, DDS
// name satyrr_v<major>_msgs::msg::dds_::<Type>_) or the never-versioned hello (satyrr::hello).
enum class Module : std::uint8_t { kWire, kHello };

struct Topic {
  const char* key;   // "teleop_command"
  const char* name;  // the DDS topic name's pattern, rt/{robot}/teleop_command
  const char* type;  // the message, "TeleopCommand"
  Module module;
  const char* writer_qos;    // "command_writer"
  const char* reader_qos;    // "command_reader"
  const char* recorder_qos;  // "recorder_best_effort_reader"
  Protection protection;
  std::uint32_t writers;  // Role bits
  std::uint32_t readers;  // Role bits

  constexpr bool written_by(Role r) const { return (writers & r) != 0U; }
  constexpr bool read_by(Role r) const { return (readers & r) != 0U; }
  // True when `scoped` (a generated type's name, "satyrr_v2_msgs::msg::dds_::TeleopCommand_"
  // or "satyrr::hello::ProtocolHello") names this topic's type: its last component is `type`,
  // with ROS 2's DDS trailing '_' for a wire type.
  constexpr bool has_type(std::string_view scoped) const {
    if (module == Module::kWire) {
      if (scoped.empty() || scoped.back() != '_') return false;
      scoped.remove_suffix(1);
    }
    const std::string_view t(type);
    return scoped.size() > t.size() + 2 && scoped.substr(scoped.size() - t.size()) == t &&
           scoped.substr(scoped.size() - t.size() - 2, 2) == "::";
  }
};

// The placeholder of the robot's name in a topic name pattern.
inline constexpr std::string_view kRobotPlaceholder = "{robot}";
// The robot name every agent uses unless its config names one (dds.robot_name).
inline constexpr std::string_view kDefaultRobotName = "satyrr";

// A robot's name is a ROS 2 name token (rosidl's rule): [a-z][a-z0-9_]*, no "__", no
// trailing '_'. It is part of every topic name of the robot, so a ROS 2 node finds them.
constexpr bool valid_robot_name(std::string_view n) {
  if (n.empty() || n.size() > 64 || n.front() < 'a' || n.front() > 'z' || n.back() == '_')
    return false;
  for (std::size_t i = 0; i < n.size(); ++i) {
    const char c = n[i];
    const bool ok = (c >= 'a' && c <= 'z') || (c >= '0' && c <= '9') || c == '_';
    if (!ok || (c == '_' && i + 1 < n.size() && n[i + 1] == '_')) return false;
  }
  return true;
}

// A topic name pattern (rt/{robot}/teleop_command) for the robot named `robot`.
inline std::string resolve(std::string_view pattern, std::string_view robot) {
  std::string out(pattern);
  const std::size_t at = out.find(kRobotPlaceholder);
  if (at != std::string::npos) out.replace(at, kRobotPlaceholder.size(), robot);
  return out;
}

// The DDS topic name of `row` for the robot named `robot`: rt/alpha/teleop_command.
inline std::string dds_name(const Topic& row, std::string_view robot) {
  return resolve(row.name, robot);
}

// The robot whose `row` topic `dds` names (rt/alpha/robot_state -> alpha), or "" when
// `dds` is not a name of `row` (another topic, or no valid robot name in it).
inline std::string robot_of(const Topic& row, std::string_view dds) {
  const std::string_view pattern(row.name);
  const std::size_t at = pattern.find(kRobotPlaceholder);
  if (at == std::string_view::npos) return {};
  const std::string_view head = pattern.substr(0, at);
  const std::string_view tail = pattern.substr(at + kRobotPlaceholder.size());
  if (dds.size() <= head.size() + tail.size() || dds.substr(0, head.size()) != head ||
      dds.substr(dds.size() - tail.size()) != tail)
    return {};
  const std::string_view robot = dds.substr(head.size(), dds.size() - head.size() - tail.size());
  return valid_robot_name(robot) ? std::string(robot) : std::string();
}

// The same for the default robot (kDefaultRobotName): tests, and the experiment harness's
// trace, which has one robot and no DDS config.
inline std::string dds_name(const Topic& row) { return dds_name(row, kDefaultRobotName); }

// The ROS 2 name of a wire topic, /alpha/teleop_command (DDS "rt/" prefix -> "/"); the
// hello is no ROS topic: its DDS name with a leading '/'.
inline std::string ros_name(const Topic& row, std::string_view robot) {
  const std::string dds = dds_name(row, robot);
  if (dds.rfind("rt/", 0) == 0) return dds.substr(2);
  return "/" + dds;
}

}  // namespace satyrr::topics
