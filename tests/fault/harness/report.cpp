#include "report.hpp"

#include <cstdio>
#include <sstream>

namespace satyrr::fault {
namespace {

std::string f(const char* fmt, double v) {
  char b[64];
  std::snprintf(b, sizeof b, fmt, v);
  return b;
}

std::string wire(const DirectionResult& d) {
  std::ostringstream o;
  o << "tx " << d.sent << " rx " << d.arrived;
  if (d.dropped > 0) o << " drop " << d.dropped;
  if (d.tbf_sent + d.tbf_dropped > 0) o << " tbf sent " << d.tbf_sent << " drop " << d.tbf_dropped;
  if (d.netem_sent + d.netem_dropped > 0)
    o << " netem sent " << d.netem_sent << " drop " << d.netem_dropped;
  o << " = " << f("%.2f", d.wire_loss_percent) << "% loss";
  if (d.delayer.ran) {
    o << "; held p50 " << f("%.2f", d.delayer.hold_p50_ms) << " p99 "
      << f("%.2f", d.delayer.hold_p99_ms) << " ms";
    if (d.delayer.overtaken > 0) o << ", overtaken " << d.delayer.overtaken;
    if (d.delayer.duplicated > 0) o << ", dup " << d.delayer.duplicated;
  }
  if (d.meta_dropped > 0) o << "; discovery drop " << d.meta_dropped << "/" << d.meta_arrived;
  return o.str();
}

std::string monitor(const DirectionResult& d) {
  std::ostringstream o;
  o << "rx " << static_cast<long long>(d.received) << " lost " << static_cast<long long>(d.lost)
    << " = " << f("%.2f", d.loss_percent) << "%";
  if (d.reordered > 0) o << " reord " << static_cast<long long>(d.reordered);
  if (d.duplicates > 0) o << " dup " << static_cast<long long>(d.duplicates);
  o << "; one-way p50 " << f("%.2f", d.one_way_p50_ms) << " p99 " << f("%.2f", d.one_way_p99_ms)
    << " ms";
  return o.str();
}

}  // namespace

std::string format_report(const std::vector<ReportRow>& rows, const std::string& mechanism_line) {
  std::ostringstream o;
  int passed = 0;
  o << "==================== network-fault suite report ====================\n"
    << mechanism_line << "\n";
  for (const auto& row : rows) {
    const auto& r = row.result;
    int fails = 0, na = 0;
    for (const auto& c : row.checks) {
      if (c.not_available)
        ++na;
      else if (!c.passed)
        ++fails;
    }
    if (fails == 0 && na == 0) ++passed;
    o << "\n[" << row.scenario.name << "] injected: " << describe_fault(row.scenario) << " via "
      << r.mechanism << "; expect " << describe_expect(row.scenario.expect) << "\n"
      << "  wire  cmd  (hmi->robot): " << wire(r.command) << "\n"
      << "  wire  state(robot->hmi): " << wire(r.state) << "\n"
      << "  robot monitor (cmd):     " << monitor(r.command) << "\n"
      << "  hmi monitor (state):     " << monitor(r.state) << "; rtt p50 "
      << f("%.2f", r.rtt_p50_ms) << " ms\n";
    const YAML::Node safety = r.robot_summary ? r.robot_summary["safety"] : YAML::Node();
    o << "  supervisor at exit:      "
      << (safety && safety["state"] ? safety["state"].as<std::string>()
                                    : std::string("(not reported)"))
      << "\n";
    o << "  outcome: "
      << (fails == 0 && na == 0 ? "PASS"
          : fails > 0           ? "FAIL"
                                : "INCOMPLETE")
      << " (" << fails << " failed, " << na << " not yet available)\n";
    for (const auto& c : row.checks) {
      o << "    "
        << (c.not_available ? "N/A "
            : c.passed      ? "ok  "
                            : "FAIL")
        << " " << c.name << ": " << c.detail << "\n";
    }
  }
  o << "\n" << passed << "/" << rows.size() << " scenarios passed every check\n";
  return o.str();
}

}  // namespace satyrr::fault
