#include "netem.hpp"

#include <regex>

#include "command.hpp"

namespace satyrr::fault {

std::vector<std::string> netem_argv(const Scenario& s, const std::string& veth) {
  std::vector<std::string> a = {"tc", "qdisc", "add", "dev", veth, "root", "netem"};
  auto num = [](double v) { return std::to_string(v); };
  if (s.kind == FaultKind::kLoss) a.insert(a.end(), {"loss", num(s.loss_percent) + "%"});
  if (s.delay.delay_ms > 0.0)
    a.insert(a.end(), {"delay", num(s.delay.delay_ms) + "ms", num(s.delay.jitter_ms) + "ms"});
  if (s.delay.reorder_percent > 0.0)
    a.insert(a.end(), {"reorder", num(100.0 - s.delay.reorder_percent) + "%"});
  if (s.delay.duplicate_percent > 0.0)
    a.insert(a.end(), {"duplicate", num(s.delay.duplicate_percent) + "%"});
  return a;
}

QdiscCounts parse_qdisc_counts(const std::string& tc_output) {
  static const std::regex re(R"(Sent \d+ bytes (\d+) pkt \(dropped (\d+))");
  std::smatch m;
  QdiscCounts c;
  if (std::regex_search(tc_output, m, re)) {
    c.sent = std::stoull(m[1].str());
    c.dropped = std::stoull(m[2].str());
  }
  return c;
}

QdiscCounts qdisc_counts(const std::string& ns, const std::string& dev) {
  return parse_qdisc_counts(
      run_command(in_netns(ns, {"tc", "-s", "qdisc", "show", "dev", dev})).output);
}

}  // namespace satyrr::fault
