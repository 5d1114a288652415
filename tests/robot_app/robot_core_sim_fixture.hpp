#pragma once
// Closed-loop fixture: the robot agent's own loop (RobotLoop over RobotCore) on the
// configured devices (simulated plant, lock-step), driven by synthetic commands — no DDS, no
// clocks.
#include <cmath>
#include <memory>
#include <string>
#include <vector>

#include "robot_config.hpp"
#include "robot_devices.hpp"
#include "satyrr/robot/core/robot_core.hpp"
#include "satyrr/robot/loop/robot_loop.hpp"

namespace satyrr::robot::testing {

class RobotCoreSim {
 public:
  explicit RobotCoreSim(const std::string& config_path = SATYRR_ROBOT_YAML,
                        const std::vector<std::string>& overrides = {})
      : cfg_(load_robot_agent_config(config_path, overrides)),
        devices_(cfg_, kOrigin),
        loop_(devices_, loop_period_from_rate(cfg_.base.loop.rate_hz), cfg_.control, cfg_.safety,
              safety::EstopLatch{}, false) {
    devices_.motors().enable();
  }

  // One loop step at robot time now_ns(); `command` (if any) arrived `age_s` ago, and its
  // session's OperatorControl (the e-stop check-in) with it while checking_in.
  void step(const CommandSample* command, double age_s = 0.0) {
    const std::int64_t now = now_ns();
    loop_.step(now, now, [&](RobotLoopInputs& in) noexcept {
      in.command_present = command != nullptr;
      if (command) {
        in.command = *command;
        in.command.receive_mono_ns = now - static_cast<std::int64_t>(age_s * 1e9);
        if (checking_in) {
          in.checkin_present = true;
          in.checkin = {command->session_id, in.command.receive_mono_ns};
        }
      }
    });
    max_abs_pitch_rad_ = std::max(max_abs_pitch_rad_, std::abs(truth().pitch_rad));
    if (loop_.output().safety.motor_mode == safety::MotorMode::kBalancing &&
        loop_.output().control.fallen)
      fell_balancing_ = true;
    loop_.inputs().local_reset = false;  // a reset request lasts one step
  }
  void run(double seconds, const CommandSample* command) {
    const auto n = static_cast<int>(seconds * cfg_.base.loop.rate_hz);
    for (int i = 0; i < n; ++i) step(command);
  }

  std::int64_t now_ns() const {
    return kOrigin + static_cast<std::int64_t>(loop_.steps()) * loop_.period().period_ns;
  }
  sim::PlantState truth() const { return devices_.simulation()->truth(); }
  safety::SafetyState state() const { return loop_.output().safety.state; }
  const RobotStepOutput& out() const { return loop_.output(); }
  double max_abs_pitch_rad() const { return max_abs_pitch_rad_; }
  // The fall detector fired while the supervisor still had the motors balancing.
  bool fell_balancing() const { return fell_balancing_; }
  const sim::Plant& plant() const { return devices_.simulation()->plant(); }
  // The operator sample, link snapshot and local e-stop the next steps see.
  RobotLoopInputs& inputs() { return loop_.inputs(); }
  const RobotAgentConfig& config() const { return cfg_; }
  RobotDevices& devices() { return devices_; }

  static constexpr std::int64_t kOrigin = 1'000'000'000;
  bool checking_in = true;

 private:
  RobotAgentConfig cfg_;
  RobotDevices devices_;
  RobotLoop<core::RobotCore> loop_;
  double max_abs_pitch_rad_ = 0.0;
  bool fell_balancing_ = false;
};

inline CommandSample velocity_command(std::uint64_t session, std::uint32_t seq, double v_mps,
                                      bool arm = false) {
  CommandSample c;
  c.session_id = session;
  c.seq = seq;
  c.setpoint.mode = TeleopMode::kVelocity;
  c.setpoint.forward_velocity_mps = v_mps;
  c.setpoint.arm_request = arm;
  return c;
}

}  // namespace satyrr::robot::testing
