#include "scenario_checks.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <sstream>

namespace satyrr::fault {
namespace {

std::string fmt(double v, int prec = 2) {
  std::ostringstream o;
  o.setf(std::ios::fixed);
  o.precision(prec);
  o << v;
  return o.str();
}

void add(std::vector<Check>& out, const std::string& name, bool ok, const std::string& detail) {
  out.push_back({name, ok, false, detail});
}
void missing(std::vector<Check>& out, const std::string& name, const std::string& keys) {
  out.push_back({name, false, true, "not yet available: the agents do not report " + keys});
}

struct Transition {
  double t_s;
  std::string state;
  std::string reason;
};

// State names compared in lower case ("TELEOPERATED" and "teleoperated" are the same).
std::string lower(std::string v) {
  for (auto& c : v) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return v;
}

// The robot's transitions on the harness clock (robot_t), up to the end of the HMI session
// (what follows is the planned end of the run, not the scenario).
std::vector<Transition> transitions(const YAML::Node& rs, const ScenarioResult& r) {
  const double offset =
      rs["start_realtime_ns"]
          ? static_cast<double>(rs["start_realtime_ns"].as<std::int64_t>()) * 1e-9 -
                r.robot_start_unix_s
          : 0.0;
  std::vector<Transition> v;
  for (const auto& t : rs["safety"]["transitions"]) {
    const double t_s = t["t_s"].as<double>() + offset;
    if (r.hmi_stop_t_s > 0.0 && t_s >= r.hmi_stop_t_s) break;
    v.push_back({t_s, lower(t["state"].as<std::string>()),
                 t["reason"] ? t["reason"].as<std::string>() : ""});
  }
  return v;
}

// First transition into `state` at or after t0 (seconds, harness clock); < 0 if none.
double first_into(const std::vector<Transition>& v, const std::string& state, double t0) {
  for (const auto& t : v) {
    if (t.t_s >= t0 && t.state == state) return t.t_s;
  }
  return -1.0;
}

void check_safety(const Scenario& s, const ScenarioResult& r, std::vector<Check>& out) {
  const YAML::Node rs = r.robot_summary;
  const YAML::Node safety = rs ? rs["safety"] : YAML::Node();
  const YAML::Node balance = rs ? rs["balance"] : YAML::Node();
  if (balance && balance["max_abs_pitch_deg"] && balance["fell"]) {
    const double pitch = balance["max_abs_pitch_deg"].as<double>();
    add(out, "robot never falls (|pitch| < 10 deg)", pitch < 10.0 && !balance["fell"].as<bool>(),
        "max |pitch| " + fmt(pitch) + " deg, fell " + balance["fell"].as<std::string>());
  } else {
    missing(out, "robot never falls (|pitch| < 10 deg)",
            "robot_agent.balance.{max_abs_pitch_deg, fell}");
  }
  if (!safety || !safety["state"] || !safety["transitions"]) {
    missing(out, "supervisor outcome: " + describe_expect(s.expect),
            "robot_agent.safety.{state, transitions}");
  } else {
    const auto tr = transitions(rs, r);
    const std::string final_state =
        tr.empty() ? lower(safety["state"].as<std::string>()) : tr.back().state;
    std::ostringstream seen;
    for (const auto& t : tr) seen << t.state << "@" << fmt(t.t_s, 2) << " ";
    const double arm = std::max(0.0, r.arm_t_s);
    switch (s.expect) {
      case Expect::kTeleoperated: {
        const bool bad = first_into(tr, "degraded", arm + 0.5) >= 0.0 ||
                         first_into(tr, "safe_stop", arm + 0.5) >= 0.0;
        add(out, "stays teleoperated", !bad && final_state == "teleoperated",
            "transitions " + seen.str());
        break;
      }
      // A fault acts somewhere between the start and the end of switching it on (off): a
      // reaction counts from the start and must come within the bound of the end.
      case Expect::kDegraded: {
        const double on = std::max(r.fault_on_t_s, 0.0);
        const double on_done = std::max(r.fault_on_done_t_s, on);
        double deg = first_into(tr, "degraded", on);
        // A bandwidth cap drops by queue fill, not at random: the reliable e-stop check-in
        // (OperatorControl) starves too, and the robot stops for that (SAFE_STOP "operator
        // check-in lost"), before or after it degraded. Either is the designed response.
        std::string how = "degraded";
        if (s.kind == FaultKind::kBandwidth) {
          for (const auto& t : tr) {
            if (t.t_s >= on && t.state == "safe_stop" && t.reason == "operator check-in lost" &&
                (deg < 0.0 || t.t_s < deg)) {
              deg = t.t_s;
              how = "safe_stop (check-in starved)";
              break;
            }
          }
        }
        add(out,
            s.kind == FaultKind::kBandwidth
                ? "degraded (or stopped: check-in starved) within 3 s of the fault"
                : "degraded within 3 s of the fault",
            deg >= 0.0 && deg <= on_done + 3.0,
            how + "; fault on at " + fmt(on) + "-" + fmt(on_done) + " s, transitions " +
                seen.str());
        if (r.fault_off_t_s > 0.0 && s.duration_s > 0.0) {
          const double back = first_into(tr, "teleoperated", r.fault_off_t_s);
          add(out, "recovers to teleoperated within 5 s of the fault lifting",
              back >= 0.0 && back <= std::max(r.fault_off_done_t_s, r.fault_off_t_s) + 5.0,
              "lifted at " + fmt(r.fault_off_t_s) + "-" + fmt(r.fault_off_done_t_s) + " s");
        }
        break;
      }
      case Expect::kSafeStopThenRearm: {
        const double stop = first_into(tr, "safe_stop", r.fault_on_t_s);
        add(out, "safe_stop within 0.5 s of the blackout",
            stop >= 0.0 && stop <= std::max(r.fault_on_done_t_s, r.fault_on_t_s) + 0.5,
            "blackout at " + fmt(r.fault_on_t_s) + "-" + fmt(r.fault_on_done_t_s) +
                " s, transitions " + seen.str());
        const double early = first_into(tr, "teleoperated", r.fault_on_t_s);
        add(out, "no teleoperation before the operator re-arms",
            early < 0.0 || early >= r.rearm_t_s, "re-armed at " + fmt(r.rearm_t_s) + " s");
        add(out, "teleoperated within 1.5 s of re-arming",
            early >= r.rearm_t_s && early <= r.rearm_t_s + 1.5,
            "teleoperated again at " + fmt(early) + " s");
        break;
      }
    }
  }
  if (!r.hmi_summary || !r.hmi_summary["robot"] || !r.hmi_summary["robot"]["safety_state"]) {
    missing(out, "HMI sees the robot's safety state", "hmi_agent.robot.safety_state");
  } else if (safety && safety["state"]) {
    add(out, "HMI sees the robot's final safety state",
        lower(r.hmi_summary["robot"]["safety_state"].as<std::string>()) ==
            lower(safety["state"].as<std::string>()),
        "hmi " + r.hmi_summary["robot"]["safety_state"].as<std::string>());
  }
}

}  // namespace

double loss_tolerance_pp(double wire_percent) { return std::max(0.5, 0.15 * wire_percent); }
double delay_tolerance_ms(double injected_ms) { return std::max(1.0, 0.2 * injected_ms); }

std::string host_stall(const ScenarioResult& r) {
  std::string out;
  const auto check = [&out](const YAML::Node& summary, const char* who) {
    if (!summary || !summary["loop"] || !summary["loop"]["lateness_us_max"]) return;
    const double late_ms = summary["loop"]["lateness_us_max"].as<double>(0.0) / 1000.0;
    if (late_ms < kHostStallMs) return;
    char text[96];
    std::snprintf(text, sizeof text, "%s loop woke %.1f ms late", who, late_ms);
    if (!out.empty()) out += ", ";
    out += text;
  };
  check(r.robot_summary, "robot");
  check(r.hmi_summary, "hmi");
  return out;
}

std::vector<Check> check_scenario(const Scenario& s, const ScenarioResult& r,
                                  const ScenarioResult* baseline) {
  std::vector<Check> out;
  for (const auto& note : r.notes) add(out, "harness", false, note);
  add(out, "no process crashes (both exit 0)", r.robot_status == 0 && r.hmi_status == 0,
      "robot " + std::to_string(r.robot_status) + ", hmi " + std::to_string(r.hmi_status));
  for (const auto* d : {&r.command, &r.state}) {
    const std::string name = d == &r.command ? "command" : "state";
    add(out, name + " traffic went through the veth (egress and ingress counters)",
        d->sent > 1000 && d->arrived > 1000,
        "sent " + std::to_string(d->sent) + ", arrived " + std::to_string(d->arrived));
    // Fast DDS's best-effort reader discards a sample older than one it already delivered:
    // an overtaken packet never reaches the listener and the monitor counts it as lost.
    double expected = d->wire_loss_percent;
    std::string how = "wire";
    if (d->delayer.ran && d->delayer.overtaken > 0 && s.kind == FaultKind::kReorder &&
        d->sent > 0) {
      expected += 100.0 * static_cast<double>(d->delayer.overtaken) / static_cast<double>(d->sent);
      how = "wire + overtaken (discarded late by DDS)";
    }
    // tbf's counters are per packet of the whole direction: besides the commands (~85 %) the
    // OperatorControl check-in (20 Hz) with its 50 ms writer heartbeats, LinkStats and
    // discovery, and its byte-budget drops fall on those at their own rate; measured: monitor
    // 25.3 % vs wire 28.1 % with a 2 Hz OperatorControl, 26.1 % vs 31.1 % at 20 Hz. So the wire
    // figure only approximates the command loss there, and the tolerance is wider.
    const double tol = s.kind == FaultKind::kBandwidth ? std::max(1.0, 0.25 * expected)
                                                       : loss_tolerance_pp(expected);
    add(out, name + " loss: monitor within " + fmt(tol) + " pp of the " + how,
        std::fabs(d->loss_percent - expected) <= tol,
        "monitor " + fmt(d->loss_percent) + " %, expected " + fmt(expected) + " %, wire drop " +
            fmt(d->wire_loss_percent) + " %");
  }
  if (s.kind == FaultKind::kDelay) {
    const double base_cmd = baseline ? baseline->command.one_way_p50_ms : 0.0;
    const double base_state = baseline ? baseline->state.one_way_p50_ms : 0.0;
    if (!s.whole_run()) {
      // A fault for part of the run: the run's p50 is the fault-free one; its p99 is the fault's.
      const DirectionResult& d = s.affects(Direction::kCommand) ? r.command : r.state;
      const double injected = d.delayer.ran ? d.delayer.hold_p99_ms : s.delay.delay_ms;
      add(out,
          "one-way p99 within " + fmt(delay_tolerance_ms(injected)) + " ms of the injected p99",
          d.one_way_valid && std::fabs(d.one_way_p99_ms - injected) <= delay_tolerance_ms(injected),
          "monitor p99 " + fmt(d.one_way_p99_ms) + " ms, held p99 " + fmt(injected) + " ms");
    } else if (s.direction != Direction::kBoth) {
      const bool cmd = s.direction == Direction::kCommand;
      const DirectionResult& d = cmd ? r.command : r.state;
      const DirectionResult& other = cmd ? r.state : r.command;
      const double injected = d.delayer.ran ? d.delayer.hold_p50_ms : s.delay.delay_ms;
      const double added = d.one_way_p50_ms - (cmd ? base_cmd : base_state);
      add(out,
          "added one-way delay within " + fmt(delay_tolerance_ms(injected)) + " ms of the injected",
          d.one_way_valid && std::fabs(added - injected) <= delay_tolerance_ms(injected),
          "monitor +" + fmt(added) + " ms, injected (held p50) " + fmt(injected) + " ms, asked " +
              fmt(s.delay.delay_ms));
      const double other_added = other.one_way_p50_ms - (cmd ? base_state : base_cmd);
      add(out, "the other direction gains < 1 ms", std::fabs(other_added) < 1.0,
          "+" + fmt(other_added) + " ms");
    } else {
      const double injected =
          (r.command.delayer.ran ? r.command.delayer.hold_p50_ms : s.delay.delay_ms) +
          (r.state.delayer.ran ? r.state.delayer.hold_p50_ms : s.delay.delay_ms);
      const double added = r.rtt_p50_ms - (baseline ? baseline->rtt_p50_ms : 0.0);
      add(out,
          "added RTT within " + fmt(delay_tolerance_ms(injected)) +
              " ms of the injected round trip",
          r.rtt_valid && std::fabs(added - injected) <= delay_tolerance_ms(injected),
          "monitor +" + fmt(added) + " ms, injected " + fmt(injected) + " ms");
    }
  }
  if (s.kind == FaultKind::kReorder) {
    const DelayerCounts& d = r.command.delayer;
    add(out, "the delayer reordered packets", d.ran && d.overtaken > 0,
        std::to_string(d.overtaken) + " overtaken");
  }
  if (s.kind == FaultKind::kDuplicate) {
    const DelayerCounts& d = r.command.delayer;
    add(out, "the duplicates reached the robot's host",
        d.ran && d.duplicated > 0 && r.command.copies == d.duplicated,
        std::to_string(d.duplicated) + " sent, " + std::to_string(r.command.copies) +
            " on the wire");
    add(out, "the robot's DDS reader delivers no duplicate to the monitor",
        r.command.duplicates == 0.0,
        std::to_string(static_cast<long long>(r.command.duplicates)) +
            " duplicates seen by the monitor");
  }
  if (r.command.delayer.ran || r.state.delayer.ran) {
    add(out, "fault_delayer had no errors", r.command.delayer.errors + r.state.delayer.errors == 0,
        std::to_string(r.command.delayer.errors + r.state.delayer.errors) + " errors");
  }
  check_safety(s, r, out);
  return out;
}

}  // namespace satyrr::fault
