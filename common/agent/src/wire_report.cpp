#include "satyrr/agent/wire_report.hpp"

#include <satyrr_msgs/wire.hpp>

#include "satyrr/agent/hello_exchange.hpp"
#include "satyrr/agent/status_line.hpp"

namespace satyrr::agent {

void emit_wire_report(YAML::Emitter& out, const peers::PeerTable& t, const TopicCounts& failures) {
  out << YAML::Key << "protocol" << YAML::Value << YAML::Flow << YAML::BeginMap;
  out << YAML::Key << "major" << YAML::Value << kWireMajor;
  out << YAML::Key << "minor" << YAML::Value << kWireMinor;
  out << YAML::Key << "name" << YAML::Value << peers::protocol_name(kWireMajor, kWireMinor);
  out << YAML::Key << "software_version" << YAML::Value << software_version();
  out << YAML::EndMap;
  out << YAML::Key << "peers" << YAML::Value << YAML::BeginSeq;
  for (std::size_t i = 0; i < t.count(); ++i) {
    const peers::Peer& p = t.peer(i);
    out << YAML::Flow << YAML::BeginMap;
    out << YAML::Key << "role" << YAML::Value << p.hello.role;
    out << YAML::Key << "session_id" << YAML::Value << p.hello.session_id;
    out << YAML::Key << "protocol" << YAML::Value
        << peers::protocol_name(p.hello.protocol_major, p.hello.protocol_minor);
    out << YAML::Key << "protocol_major" << YAML::Value << p.hello.protocol_major;
    out << YAML::Key << "protocol_minor" << YAML::Value << p.hello.protocol_minor;
    out << YAML::Key << "software_version" << YAML::Value << p.hello.software_version;
    out << YAML::Key << "compatible" << YAML::Value << p.compatible;
    out << YAML::Key << "alive" << YAML::Value << p.alive;
    out << YAML::EndMap;
  }
  out << YAML::EndSeq;
  out << YAML::Key << "peers_dropped" << YAML::Value << t.dropped();
  out << YAML::Key << "deserialise_failures" << YAML::Value << YAML::BeginMap;
  for (const auto& [topic, n] : failures) out << YAML::Key << topic << YAML::Value << n;
  out << YAML::EndMap;
}

std::string format_wire_status(const peers::PeerTable& t, const TopicCounts& failures,
                               bool always_count) {
  std::string s = peers::format_incompatible(t);
  auto add = [&s](const std::string& part) {
    if (!s.empty()) s += "  ";
    s += part;
  };
  bool any = false;
  for (const auto& [topic, n] : failures) {
    if (n == 0) continue;
    add("undecodable " + topic + " " + std::to_string(n));
    any = true;
  }
  if (!any && always_count) add("undecodable 0");
  return s;
}

std::string compact_wire_warning(const peers::PeerTable& t, const TopicCounts& failures) {
  std::vector<std::string> incompatible;
  for (std::size_t i = 0; i < t.count(); ++i) {
    const peers::Peer& p = t.peer(i);
    if (!p.alive || p.compatible) continue;
    incompatible.push_back((p.hello.role.empty() ? std::string("?") : p.hello.role) + " v" +
                           std::to_string(p.hello.protocol_major));
  }
  std::uint64_t undecodable = 0;
  for (const auto& [topic, n] : failures) undecodable += n;
  return wire_warning(incompatible, undecodable);
}

}  // namespace satyrr::agent
