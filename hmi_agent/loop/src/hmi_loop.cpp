#include "satyrr/hmi/loop/hmi_loop.hpp"

#include <algorithm>
#include <stdexcept>

namespace satyrr::hmi {

TeleopSetpoint within_robot_limits(const TeleopSetpoint& s, const RobotStateSample& robot,
                                   bool& capped) noexcept {
  capped = false;
  if (s.mode != TeleopMode::kVelocity) return s;
  TeleopSetpoint out = s;
  const auto cap = [&capped](double v, double limit) {
    if (!(limit > 0.0)) return v;
    const double c = std::clamp(v, -limit, limit);
    if (c != v) capped = true;
    return c;
  };
  out.forward_velocity_mps = cap(s.forward_velocity_mps, robot.top_speed_mps);
  out.yaw_rate_radps = cap(s.yaw_rate_radps, robot.max_yaw_rate_radps);
  return out;
}

HmiLoop::HmiLoop(const HmiLoopConfig& config, HmiDevice* device, JoystickInput* joystick)
    : config_(config),
      device_(device),
      joystick_(joystick),
      arm_pulse_ns_(static_cast<std::int64_t>(config.op.arm_pulse_s * 1e9)) {
  if (config_.input == InputKind::kDevices) {
    if (device_ == nullptr)
      throw std::invalid_argument("HmiLoop: devices input without an HMI device");
    if (config_.core.pilot.source == InputSource::kJoystick && joystick_ == nullptr) {
      throw std::invalid_argument(
          "HmiLoop: the pilot's source is the joystick, but there is no joystick");
    }
    pipeline_ = std::make_unique<HmiPipeline>(config_.core);
  }
}

const HmiLoopOutput& HmiLoop::step(std::int64_t now, const HmiLoopInput& in) noexcept {
  out_.link_up =
      in.robot_samples > 0 &&
      static_cast<double>(now - in.robot.receive_mono_ns) * 1e-9 < config_.op.link_timeout_s;
  compute_setpoint(now, in);
  out_.setpoint = within_robot_limits(out_.setpoint, in.robot, out_.capped_by_robot);
  if (!out_.link_up) {
    // Link down: stop commanding motion (the robot safe-stops on its own as well).
    out_.setpoint = stopped(out_.setpoint);
    if (out_.stop_reason == StopReason::kNone) out_.stop_reason = StopReason::kLinkDown;
  }
  update_arming(now, in);
  out_.setpoint.arm_request = now >= arm_from_mono_ns_ && now < arm_until_mono_ns_;
  return out_;
}

void HmiLoop::compute_setpoint(std::int64_t now, const HmiLoopInput& in) noexcept {
  const RobotStateSample& robot = in.robot;
  const bool driven = out_.link_up && robot.driven;
  if (config_.input == InputKind::kScripted) {
    // The scripted operator behaves like a person: it stands still (zero command) while the
    // robot waits to be armed, and plays its profile from the moment the robot is driven.
    if (driven && !script_started_) {
      script_started_ = true;
      script_start_mono_ns_ = now;
    }
    const ScriptOutput o =
        driven && script_started_
            ? evaluate(config_.script, static_cast<double>(now - script_start_mono_ns_) * 1e-9)
            : ScriptOutput{};
    out_.setpoint = TeleopSetpoint{
        TeleopMode::kVelocity, o.forward_velocity_mps, o.yaw_rate_radps, 0.0, 0.0, 0.0, false};
    out_.scripted = true;
    out_.sample_stamp_realtime_ns = in.now_realtime_ns;
    out_.stop_reason = StopReason::kNone;
    return;
  }
  device_->observe(OperatorView{robot.balance_valid, driven, robot.position_m, robot.velocity_mps});
  device_->read(step_in_.raw, now);
  if (joystick_ != nullptr) step_in_.joystick = joystick_->poll();
  // Force feedback only while the robot link is up: on a link loss it ramps out, the local
  // spring stays (the operator is leaning on it).
  step_in_.force_feedback = out_.link_up ? in.force_feedback : ForceFeedbackInput{};
  step_in_.feedback.operator_enable = in.feedback_enable;
  step_in_.feedback.driving = driven;
  step_in_.feedback.robot_velocity_mps = robot.velocity_mps;
  step_in_.robot_port = in.robot_port;
  step_in_.actuators_enable = true;
  step_in_.now_mono_ns = now;
  pipeline_->step(step_in_, config_.period_s, out_.pipeline);
  device_->write(out_.pipeline.actuator_force_n, true, now);
  out_.setpoint = out_.pipeline.setpoint;
  out_.scripted = false;
  out_.sample_stamp_realtime_ns = out_.pipeline.sample_stamp_realtime_ns;
  out_.stop_reason = out_.pipeline.stop_reason;
}

void HmiLoop::update_arming(std::int64_t now, const HmiLoopInput& in) noexcept {
  if (in.arm_press_mono_ns != last_arm_press_mono_ns_) {
    last_arm_press_mono_ns_ = in.arm_press_mono_ns;
    arm_from_mono_ns_ = in.arm_press_mono_ns;
    arm_until_mono_ns_ = in.arm_press_mono_ns + arm_pulse_ns_;
  }
  if (in.robot.safety_state != last_robot_state_) {
    next_auto_arm_mono_ns_ = now + kAutoArmDelayNs;
    last_robot_state_ = in.robot.safety_state;
  }
  if (config_.op.auto_arm && out_.link_up && in.robot.waits_for_arm &&
      now >= next_auto_arm_mono_ns_) {
    arm_from_mono_ns_ = now;
    arm_until_mono_ns_ = now + arm_pulse_ns_;
    next_auto_arm_mono_ns_ = now + kAutoArmRepeatNs;
  }
}

}  // namespace satyrr::hmi
