#include "satyrr/recorder/replay_plan.hpp"

#include <algorithm>

namespace satyrr::recorder {

namespace {

bool ready(std::uint32_t s) { return s != wire::SAFETY_STATE_IDLE; }

}  // namespace

bool make_replay_plan(const std::vector<Timed<wire::TeleopCommand>>& commands,
                      const std::vector<Timed<wire::OperatorControl>>& operator_controls,
                      const std::vector<Timed<wire::RobotState>>& states,
                      std::optional<std::uint64_t> session, ReplayPlan& plan, std::string& error) {
  plan = {};
  if (commands.empty()) {
    error = "the bag holds no TeleopCommand";
    return false;
  }
  plan.recorded_session_id = session ? *session : commands.front().sample.header().session_id();
  std::vector<const Timed<wire::TeleopCommand>*> cmds;
  for (const auto& c : commands) {
    if (c.sample.header().session_id() == plan.recorded_session_id) cmds.push_back(&c);
  }
  if (cmds.empty()) {
    error = "the bag holds no TeleopCommand of session " + std::to_string(plan.recorded_session_id);
    return false;
  }
  std::stable_sort(cmds.begin(), cmds.end(),
                   [](const auto* a, const auto* b) { return a->t_ns < b->t_ns; });
  const auto first_ready = std::find_if(
      states.begin(), states.end(), [](const auto& s) { return ready(s.sample.safety_state()); });
  if (first_ready == states.end()) {
    error =
        "the bag holds no RobotState of a robot ready to arm (BALANCING or later): nothing to "
        "align the replay to";
    return false;
  }
  const std::int64_t t0 = first_ready->t_ns;
  for (const auto* c : cmds) {
    if (c->t_ns < t0) continue;
    plan.commands.push_back(c->sample);
    plan.command_offsets_s.push_back(static_cast<double>(c->t_ns - t0) * 1e-9);
  }
  if (plan.commands.empty()) {
    error = "every TeleopCommand of the session came before the robot was ready";
    return false;
  }
  plan.duration_s = plan.command_offsets_s.back();
  for (const auto& o : operator_controls) {
    if (o.sample.header().session_id() != plan.recorded_session_id) continue;
    plan.operator_controls.push_back(o.sample);
    plan.operator_offsets_s.push_back(std::max(0.0, static_cast<double>(o.t_ns - t0) * 1e-9));
  }
  // The distance the recorded robot drove from the start to its last state.
  const double p0 = first_ready->sample.position_m();
  double p1 = p0;
  for (auto it = first_ready; it != states.end(); ++it) {
    if (it->sample.balance_valid()) p1 = it->sample.position_m();
  }
  plan.has_distance = first_ready->sample.balance_valid();
  plan.recorded_distance_m = p1 - p0;
  return true;
}

void restamp(wire::StreamHeader& h, std::uint64_t session_id, std::uint32_t seq,
             std::int64_t now_realtime_ns) {
  h.session_id(session_id);
  h.seq(seq);
  h.sample_stamp_realtime_ns(now_realtime_ns);
  h.send_stamp_realtime_ns(now_realtime_ns);
}

}  // namespace satyrr::recorder
