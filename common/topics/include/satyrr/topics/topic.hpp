#pragma once
// One DDS topic of the project, as the topic table (idl/topics.tsv) states it: its name, its
// type, the QoS profiles of its endpoints (deploy/dds/satyrr_profiles.xml), its DDS Security
// protection and the roles that write and read it. The rows are generated from the table into
// satyrr/topics/topic_table.hpp (satyrr::topics::kTeleopCommand, ..., kAll): no topic name is
// written anywhere else.
#include <cstdint>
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

// Which IDL module holds the type: the versioned wire (satyrr::msg::v<major>) or the
// never-versioned hello (satyrr::hello).
enum class Module : std::uint8_t { kWire, kHello };

struct Topic {
  const char* key;   // "teleop_command"
  const char* name;  // the DDS topic name (satyrr/teleop_command)
  const char* type;  // the IDL struct, "TeleopCommand"
  Module module;
  const char* writer_qos;    // "command_writer"
  const char* reader_qos;    // "command_reader"
  const char* recorder_qos;  // "recorder_best_effort_reader"
  Protection protection;
  std::uint32_t writers;  // Role bits
  std::uint32_t readers;  // Role bits

  constexpr bool written_by(Role r) const { return (writers & r) != 0U; }
  constexpr bool read_by(Role r) const { return (readers & r) != 0U; }
  // True when `scoped` (a generated type's name, "satyrr::msg::v1::TeleopCommand") names this
  // topic's type: its last component is `type`.
  constexpr bool has_type(std::string_view scoped) const {
    const std::string_view t(type);
    return scoped.size() > t.size() && scoped.substr(scoped.size() - t.size()) == t &&
           scoped.substr(scoped.size() - t.size() - 2, 2) == "::";
  }
};

}  // namespace satyrr::topics
