#pragma once
// Closed-loop fixture: the robot agent's own step (RobotCore) over the configured devices
// (simulated plant, lock-step), driven by synthetic commands — no DDS, no clocks.
#include <cmath>
#include <memory>

#include "robot_config.hpp"
#include "robot_core.hpp"
#include "robot_devices.hpp"

namespace satyrr::robot::testing {

class RobotCoreSim {
 public:
  explicit RobotCoreSim(const std::string& config_path = SATYRR_ROBOT_YAML)
      : cfg_(load_robot_agent_config(config_path)),
        devices_(cfg_, kOrigin),
        core_(cfg_.control, cfg_.safety, {}, false),
        period_ns_(static_cast<std::int64_t>(std::llround(1e9 / cfg_.base.loop.rate_hz))) {
    devices_.motors().enable();
  }

  // One loop step at robot time now_ns(); `command` (if any) arrived `age_s` ago.
  void step(const CommandSample* command, double age_s = 0.0) {
    const std::int64_t now = now_ns();
    const std::int64_t device_now = devices_.device_now_mono_ns(now);
    devices_.motors().cycle(motor_command_, device_now, in_.motors);
    devices_.imu().poll(device_now, in_.imu);
    in_.command_present = command != nullptr;
    if (command) {
      in_.command = *command;
      in_.command.receive_mono_ns = now - static_cast<std::int64_t>(age_s * 1e9);
    }
    in_.link = link_;
    in_.estop = estop_;
    in_.now_mono_ns = now;
    in_.device_now_mono_ns = device_now;
    in_.dt_s = static_cast<double>(period_ns_) * 1e-9;
    core_.step(in_, out_);
    motor_command_ = out_.motors;
    devices_.tick(period_ns_, now);
    ++steps_;
    max_abs_pitch_rad_ = std::max(max_abs_pitch_rad_, std::abs(truth().pitch_rad));
    estop_.hmi_reset = false;
    estop_.local_reset = false;
  }
  void run(double seconds, const CommandSample* command) {
    const auto n = static_cast<int>(seconds * cfg_.base.loop.rate_hz);
    for (int i = 0; i < n; ++i) step(command);
  }

  std::int64_t now_ns() const { return kOrigin + steps_ * period_ns_; }
  sim::PlantState truth() const { return devices_.simulation()->truth(); }
  safety::SafetyState state() const { return out_.safety.state; }
  const RobotStepOutput& out() const { return out_; }
  double max_abs_pitch_rad() const { return max_abs_pitch_rad_; }
  safety::LinkInput& link() { return link_; }
  safety::EstopInput& estop() { return estop_; }
  RobotDevices& devices() { return devices_; }

  static constexpr std::int64_t kOrigin = 1'000'000'000;

 private:
  RobotAgentConfig cfg_;
  RobotDevices devices_;
  RobotCore core_;
  std::int64_t period_ns_;
  RobotStepInput in_{};
  RobotStepOutput out_{};
  MotorSetCommand motor_command_{};
  safety::LinkInput link_{};
  safety::EstopInput estop_{};
  std::int64_t steps_ = 0;
  double max_abs_pitch_rad_ = 0.0;
};

inline CommandSample velocity_command(std::uint64_t session, std::uint32_t seq, double v_mps, bool arm = false) {
  CommandSample c;
  c.session_id = session;
  c.seq = seq;
  c.mode = CommandMode::kVelocity;
  c.forward_velocity_mps = v_mps;
  c.arm_request = arm;
  return c;
}

}  // namespace satyrr::robot::testing
