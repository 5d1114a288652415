#include "lockstep_hmi.hpp"

#include <algorithm>
#include <cmath>

#include "hmi_wire_convert.hpp"
#include "lockstep_wire.hpp"

namespace satyrr::experiment {
namespace {

// Experiment 2's gains: the velocity mapping's slopes and top speed scaled, the top capped.
constexpr double kScaledVelocityMaxMps = 1.4;

void scale_velocity_gains(hmi::PilotProfile& p, double k) {
  if (k == 1.0) return;
  hmi::TwoSlopeMap& v = p.velocity;
  v.slope_1 *= k;
  v.slope_2 *= k;
  v.output_max = std::min(v.output_max * k, kScaledVelocityMaxMps);
  v.c_swp = v.slope_1 * (v.switch_point - v.dead_band);
  // Continuity at input_max with the capped top: the second slope follows.
  v.slope_2 = (v.output_max - v.c_swp) / (v.input_max - v.switch_point);
  p.validate();
}

// hmi_agent's config with the run's pilot profile, input and mapping; the simulated operator
// arms the robot (auto_arm).
hmi::HmiAgentConfig hmi_config_for(const RunSpec& spec) {
  hmi::HmiAgentConfig c =
      hmi::load_hmi_agent_config(spec.hmi_config, {"pilot_file=" + spec.pilot_profile});
  hmi::PilotProfile& profile = c.setup.core.pilot;
  profile.mapping = spec.mapping == Mapping::kVelocity ? hmi::MappingMode::kVelocity
                                                       : hmi::MappingMode::kAcceleration;
  profile.source =
      spec.input == InputDevice::kHmi ? hmi::InputSource::kTorso : hmi::InputSource::kJoystick;
  scale_velocity_gains(profile, spec.gain_scale);
  c.op.auto_arm = true;
  return c;
}

hmi_sim::PilotBodyParams pilot_body_for(const PilotParams& pilot) {
  hmi_sim::PilotBodyParams body;
  body.reaction_lag_s = pilot.reaction_lag_s;
  body.lean_bandwidth_hz = pilot.lean_bandwidth_hz;
  body.twist_bandwidth_hz = pilot.twist_bandwidth_hz;
  return body;
}

std::int64_t period_ns_of(double period_s) {
  return static_cast<std::int64_t>(std::llround(period_s * 1e9));
}

}  // namespace

LockStepHmi::LockStepHmi(const RunSpec& spec, const PilotParams& pilot)
    : cfg_(hmi_config_for(spec)),
      device_(cfg_.setup.core, pilot_body_for(pilot), hmi_sim::PilotScript{}.then(0.0, 0.0),
              kHmiPeriodS),
      joystick_(spec.input == InputDevice::kJoystick
                    ? std::make_unique<PipedJoystick>(cfg_.setup.joystick_axes)
                    : nullptr),
      loop_(hmi::HmiLoopConfig{hmi::InputKind::kDevices, cfg_.script, cfg_.setup.core, cfg_.op,
                               kHmiPeriodS},
            &device_, joystick_ ? &joystick_->device : nullptr),
      operator_period_ns_(period_ns_of(cfg_.op.checkin_period_s)),
      hmi_state_period_ns_(
          static_cast<std::int64_t>(std::llround(1e9 / cfg_.op.hmi_state_rate_hz))) {}

void LockStepHmi::receive(const ChainTime& t, ChainLink& link) noexcept {
  std::span<const std::uint8_t> bytes;
  while (link.states.receive(t.t_ns, bytes)) {
    if (!state_codec_.decode(bytes, state_rx_)) continue;
    in_.robot = hmi::to_robot_state_sample(state_rx_, t.now_ns);
    ++in_.robot_samples;
  }
  in_.now_realtime_ns = t.now_ns;
}

void LockStepHmi::step(const ChainTime& t, ChainLink& link, WireLog& log) {
  const hmi::HmiLoopOutput& o = loop_.step(t.now_ns, in_);
  // TeleopCommand, as hmi_agent's edge fills it.
  stamp_lockstep_header(command_msg_.header(), kHmiSessionId, ++command_seq_, t.now_ns);
  hmi::to_msg(o, command_msg_);
  const std::span<const std::uint8_t> command = command_codec_.encode(command_msg_);
  link.commands.send(t.t_ns, command);
  log.record(TraceTopic::kTeleopCommand, command, t.now_ns);
  if (t.t_ns >= next_operator_ns_) {
    // The operator's check-in: no e-stop, no enable (the robot balances by itself).
    stamp_lockstep_header(operator_msg_.header(), kHmiSessionId, ++operator_seq_, t.now_ns);
    operator_msg_.estop(false);
    const std::span<const std::uint8_t> op = operator_codec_.encode(operator_msg_);
    link.operator_controls.send(t.t_ns, op);
    log.record(TraceTopic::kOperatorControl, op, t.now_ns);
    next_operator_ns_ += operator_period_ns_;
  }
  if (log.keeps() && t.t_ns >= next_hmi_state_ns_) {
    stamp_lockstep_header(hmi_state_msg_.header(), kHmiSessionId, ++hmi_state_seq_, t.now_ns);
    hmi::to_msg(o, false, hmi_state_msg_);
    log.record(TraceTopic::kHmiState, hmi_state_codec_.encode(hmi_state_msg_), t.now_ns);
    next_hmi_state_ns_ += hmi_state_period_ns_;
  }
}

}  // namespace satyrr::experiment
