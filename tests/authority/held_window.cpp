#include "held_window.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <satyrr_msgs/wire.hpp>

namespace satyrr::testing {
namespace {

namespace msg = satyrr::wire;

bool held(const RobotStateRecord& r, std::uint64_t hmi_session) {
  return r.state == msg::SAFETY_STATE_TELEOPERATED && r.controller_session_id == hmi_session;
}

std::string at(const char* text, double t_s, std::uint32_t reason) {
  char buf[128];
  std::snprintf(buf, sizeof buf, "%s at t %.3f (reason %u)", text, t_s, reason);
  return buf;
}

}  // namespace

HeldWindow judge_held_window(const std::vector<RobotStateRecord>& rs, std::uint64_t hmi_session,
                             bool attack, const std::string& what) {
  HeldWindow out;
  if (rs.empty()) {
    out.failures.push_back(what + ": no RobotState");
    out.summary = what + ": no RobotState";
    return out;
  }
  // The largest overrun jump between consecutive states: a host stall when large enough.
  std::size_t stall_at = 0;
  std::uint32_t stall = 0;
  for (std::size_t i = 1; i < rs.size(); ++i) {
    const std::uint32_t jump = rs[i].loop_overruns - rs[i - 1].loop_overruns;
    if (jump > stall) {
      stall = jump;
      stall_at = i;
    }
  }
  if (stall < kHostStallOverruns) stall = 0;
  out.stall_overruns = stall;

  for (std::size_t k = 0; k < rs.size(); ++k) {
    const RobotStateRecord& r = rs[k];
    const bool changed = k == 0 || r.state != rs[k - 1].state || r.reason != rs[k - 1].reason ||
                         r.controller_session_id != rs[k - 1].controller_session_id;
    if (!changed && !(stall > 0 && k == stall_at)) continue;
    char buf[128];
    std::snprintf(buf, sizeof buf, "t %.3f state %u reason %u controller %llx overruns %u%s\n",
                  r.t_s, r.state, r.reason,
                  static_cast<unsigned long long>(r.controller_session_id), r.loop_overruns,
                  stall > 0 && k == stall_at ? " (stall)" : "");
    out.transitions += buf;
  }

  // The state: held throughout, except one stall's stale departure and the HMI's re-arm.
  std::size_t i = 0;
  while (i < rs.size() && held(rs[i], hmi_session)) ++i;
  if (i < rs.size()) {
    const RobotStateRecord& d = rs[i];
    const bool with_the_stall = stall > 0 && d.state != msg::SAFETY_STATE_TELEOPERATED &&
                                d.reason == msg::SAFETY_REASON_COMMAND_STALE &&
                                std::abs(d.t_s - rs[stall_at].t_s) <= kStallDepartureWindowS;
    std::size_t back = i;
    if (with_the_stall) {
      while (back < rs.size() && !held(rs[back], hmi_session) &&
             rs[back].t_s - d.t_s <= kStallRecoveryS)
        ++back;
    }
    if (with_the_stall && back < rs.size() && held(rs[back], hmi_session)) {
      out.stall_departure_excused = true;
      i = back;
      while (i < rs.size() && held(rs[i], hmi_session)) ++i;
    } else if (with_the_stall) {
      char text[160];
      std::snprintf(text, sizeof text,
                    "not back in TELEOPERATED under the HMI's session within %.1f s of a host "
                    "stall's stale stop",
                    kStallRecoveryS);
      out.failures.push_back(what + ": " + at(text, d.t_s, d.reason));
      i = rs.size();
    }
    if (i < rs.size()) {
      const RobotStateRecord& f = rs[i];
      if (f.state != msg::SAFETY_STATE_TELEOPERATED)
        out.failures.push_back(what + ": " + at("left TELEOPERATED", f.t_s, f.reason));
      if (f.controller_session_id != hmi_session)
        out.failures.push_back(what + ": " + at("control moved", f.t_s, f.reason));
    }
  }

  // The motion, over the whole window (a stall's safe stop from standing does not move it).
  double max_v = 0.0, min_x = rs.front().position_m, max_x = min_x;
  for (const auto& r : rs) {
    max_v = std::max(max_v, std::abs(r.velocity_mps));
    min_x = std::min(min_x, r.position_m);
    max_x = std::max(max_x, r.position_m);
  }
  if (max_v >= 0.1) out.failures.push_back(what + ": the robot moved");
  if (max_x - min_x >= 0.1) out.failures.push_back(what + ": the robot travelled");

  // Loop overruns: this machine's two cores are shared with other workers' real-time loops
  // (SCHED_FIFO 80 as ours), which make a few on their own; the attack may not add more than
  // 1 % of the steps (one overrun is one late step of 1.2 ms), the excused stall not counted.
  const std::uint32_t overruns = rs.back().loop_overruns - rs.front().loop_overruns;
  char line[256];
  std::snprintf(line, sizeof line, "%s: %u loop overruns in %zu steps", what.c_str(), overruns,
                rs.size());
  out.summary = line;
  if (stall > 0)
    out.summary += ", " + std::to_string(stall) + " of them at once (host stall, excused)";
  if (out.stall_departure_excused)
    out.summary += "; its stale SAFE_STOP and the HMI's re-arm excused";
  const std::size_t allowed = std::max<std::size_t>(2, rs.size() / 100);
  out.steps = rs.size();
  if (attack && overruns - stall > allowed) {
    out.only_overruns_over_budget = out.failures.empty();
    out.failures.push_back(what + ": loop overruns " + std::to_string(overruns - stall) + " > " +
                           std::to_string(allowed));
  }
  return out;
}

bool loaded_host_explains(const HeldWindow& attack, const HeldWindow& quiet) noexcept {
  return attack.only_overruns_over_budget && quiet.only_overruns_over_budget &&
         quiet.steps * 2 >= attack.steps;
}

}  // namespace satyrr::testing
