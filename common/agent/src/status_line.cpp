#include "satyrr/agent/status_line.hpp"

#include <cstdio>

namespace satyrr::agent {
namespace {

std::string link_part(const char* tag, const LinkBrief& b, bool with_latency) {
  std::string s = tag;
  if (!b.known) return s.append(" -");
  char buf[48];
  std::snprintf(buf, sizeof buf, b.loss_percent_window < 9.95 ? " %.1f%%" : " %.0f%%",
                b.loss_percent_window);
  s += buf;
  if (with_latency) {
    if (b.one_way_valid) {
      std::snprintf(buf, sizeof buf, " %.2fms", b.one_way_p99_ms);
      s += buf;
    } else {
      s += " -ms";
    }
  }
  if (b.stale) s += "?";
  return s;
}

std::string assemble(const StatusLineParts& p, const std::string& reason, bool detail,
                     bool latency) {
  // Appends only: GCC 12 at -O3 warns -Wrestrict on `"literal" + std::string&&` (PR 105651).
  std::string s = p.who;
  s.append(" ").append(p.state);
  if (!reason.empty()) s.append(" (").append(reason).append(")");
  if (detail && !p.detail.empty()) s.append(" ").append(p.detail);
  s.append(" ").append(link_part("h>r", p.hmi_to_robot, latency));
  s.append(" ").append(link_part("r>h", p.robot_to_hmi, latency));
  for (const auto& w : p.warnings) {
    if (!w.empty()) s.append(" ").append(w);
  }
  return s;
}

}  // namespace

LinkBrief brief_of(const link::LinkSnapshot& s) {
  LinkBrief b;
  b.known = s.rx.received > 0 || s.rx.lost > 0;
  b.loss_percent_window = s.rx.loss_percent_window;
  b.one_way_valid = s.rx.one_way.valid;
  b.one_way_p99_ms = s.rx.one_way.p99_ms;
  return b;
}

std::string compose_status_line(const StatusLineParts& p, std::size_t columns) {
  std::string s = assemble(p, p.reason, true, true);
  if (s.size() <= columns) return s;
  s = assemble(p, p.reason, false, true);
  if (s.size() <= columns) return s;
  s = assemble(p, p.reason, false, false);
  if (s.size() <= columns) return s;
  // Shorten the reason (the monitor shows it whole): "~" marks the cut; without room for
  // one letter of it, it goes. Whatever is still over (absurdly long warnings) is cut at
  // the limit.
  const std::size_t over = s.size() - columns;
  const std::size_t keep = p.reason.size() > over + 1 ? p.reason.size() - over - 1 : 0;
  std::string cut_reason;
  if (keep > 0) cut_reason.assign(p.reason, 0, keep).append("~");
  s = assemble(p, cut_reason, false, false);
  if (s.size() > columns) {
    s.resize(columns - 1);
    s.append("~");
  }
  return s;
}

std::string security_warning(bool insecure, std::uint64_t unauthenticated_participants) {
  if (insecure) return "INSECURE";
  if (unauthenticated_participants > 0)
    return std::string("AUTH-REF ").append(std::to_string(unauthenticated_participants));
  return "";
}

std::string wire_warning(const std::vector<std::string>& incompatible_peers,
                         std::uint64_t undecodable_samples) {
  std::string s;
  for (const auto& p : incompatible_peers)
    s.append(s.empty() ? "INCOMPAT " : " INCOMPAT ").append(p);
  if (undecodable_samples > 0)
    s.append(s.empty() ? "" : " ").append("UNDEC ").append(std::to_string(undecodable_samples));
  return s;
}

}  // namespace satyrr::agent
