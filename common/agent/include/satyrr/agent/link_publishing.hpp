#pragma once
// Edges between the link monitor's plain structs and the outside: the LinkStats DDS message
// and the YAML exit summary. Status thread only (allocation is fine there).
#include <satyrr_msgs/LinkStats.h>
#include <yaml-cpp/yaml.h>

#include "satyrr/link/link_snapshot.hpp"

namespace satyrr::agent {

void fill_link_stats(const link::LinkSnapshot& s, satyrr::msg::LinkStats& out);
// Emits the report as a YAML map value (the caller has written the key).
void emit_link_report(YAML::Emitter& out, const link::LinkReport& r);

}  // namespace satyrr::agent
