#pragma once
// The wire protocol's part of both agents' status line and exit summary: this build's
// protocol, the peers seen on the hello topic, and the samples per read topic that could not
// be decoded. Status thread only (allocation is fine there).
#include <yaml-cpp/yaml.h>

#include <cstdint>
#include <string>
#include <utility>
#include <vector>

#include "satyrr/peers/peer_table.hpp"

namespace satyrr::agent {

using TopicCounts = std::vector<std::pair<std::string, std::uint64_t>>;

// Emits three keys into the open map: `protocol` {major, minor, name, software_version},
// `peers` (a list: role, session_id, protocol, protocol_major, protocol_minor,
// software_version, compatible, alive) and `deserialise_failures` {topic: count}.
void emit_wire_report(YAML::Emitter& out, const peers::PeerTable& peers,
                      const TopicCounts& deserialise_failures);

// "peer hmi v2 INCOMPATIBLE" for each alive incompatible peer, then "undecodable <topic> <n>"
// for each read topic with failures; with `always_count`, "undecodable 0" when no topic has
// any. Joined by "  "; empty when there is nothing to say.
std::string format_wire_status(const peers::PeerTable& peers,
                               const TopicCounts& deserialise_failures, bool always_count);
// The 80-column status line's version warning (status_line.hpp's wire_warning), e.g.
// "INCOMPAT hmi v2 UNDEC 3"; empty when every alive peer is compatible and all decoded.
std::string compact_wire_warning(const peers::PeerTable& peers,
                                 const TopicCounts& deserialise_failures);

}  // namespace satyrr::agent
