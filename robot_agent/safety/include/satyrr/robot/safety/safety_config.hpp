#pragma once
// Thresholds of the safety supervisor (section `safety:` of robot.yaml, parsed by
// satyrr::robot_safety_config: satyrr/robot/safety/safety_config_yaml.hpp). Defaults are for
// the 833 Hz robot loop (1.2 ms step) talking to a 1 kHz HMI stream; each is justified
// where the parser reads it, in safety_config_yaml.cpp.
#include <string>

namespace satyrr::robot::safety {

enum class ArmTrigger { kRisingEdge, kHold };

// IDLE -> BALANCING: by itself once the controller is ready (simulation only), or only on
// the operator's explicit enable (OperatorControl.enable_count; refused otherwise with real
// motors by the robot's config loader).
enum class BalanceStart { kAutomatic, kOperatorEnable };

struct ArmConfig {
  ArmTrigger trigger = ArmTrigger::kRisingEdge;
  double hold_s = 0.5;                    // kHold: arm_request held this long
  double max_forward_velocity_mps = 0.05;  // |command| below these to arm
  double max_yaw_rate_radps = 0.1;
  double max_tilt_rad = 0.02;             // acceleration mode: operator standing upright
  double max_tilt_rate_radps = 0.2;
};

// Absolute limits beyond which a command value is absurd (not merely clamped): the
// command is rejected and the robot safe-stops with kCommandOutOfRange.
struct CommandLimits {
  double forward_velocity_mps = 2.0;
  double yaw_rate_radps = 4.0;
  double tilt_rad = 0.35;
  double tilt_rate_radps = 5.0;
  double tilt_accel_radps2 = 100.0;
};

struct SafetyConfig {
  double command_stale_s = 0.1;
  double session_timeout_s = 1.0;
  double degrade_loss_percent = 20.0;
  double degrade_latency_p99_ms = 40.0;
  double degrade_latency_hold_s = 2.5;  // > link.window_s + link.publish_period_s (SAFETY.md)
  double recover_loss_percent = 10.0;
  double recover_latency_p99_ms = 25.0;
  double recover_hold_s = 1.0;
  // Speed: the robot's top speed is control.reference.top_speed_mps (it binds in every
  // state); DEGRADED lowers it to this (> 0: a cap of 0 is refused, a stop is SAFE_STOP).
  double degraded_speed_cap_mps = 0.5;
  // Stop profiles (deceleration and jerk limit of the reference ramp to 0), applied by the
  // reference generator in place of its velocity-mode limits. SAFE_STOP, BALANCING and
  // DEGRADED's approach of its cap use safe_stop_*; ESTOPPED's controlled stop estop_*.
  double safe_stop_decel_mps2 = 1.0;
  double safe_stop_jerk_mps3 = 2.0;
  double estop_decel_mps2 = 2.0;
  double estop_jerk_mps3 = 8.0;
  double estop_max_stop_s = 4.0;  // settle then cut: damped after this at the latest
  double standstill_speed_mps = 0.05;
  double imu_stale_s = 0.05;
  double torque_limit_hold_s = 0.5;
  double speed_limit_hold_s = 0.5;
  double fault_clear_hold_s = 1.0;
  double upright_hold_s = 1.0;
  ArmConfig arm;
  CommandLimits command_limits;
  // E-stop check-in: TELEOPERATED/DEGRADED -> SAFE_STOP when no OperatorControl of the
  // controlling session arrived for this long; arming needs one within it.
  double operator_checkin_timeout_s = 0.5;
  BalanceStart balance_start = BalanceStart::kOperatorEnable;
  // E-stop latch file; a relative path is taken relative to the config file's folder.
  std::string latch_file = "estop_latch";
  // The latch store must work: a missing file starts latched (local), and while a save
  // fails arming is refused. False (simulation profiles only): a missing file is unlatched.
  bool latch_store_required = true;

  // Ranges and cross-field consistency (hysteresis, speed caps, arming near standstill);
  // throws std::invalid_argument naming the field ("safety.arm.hold_s") and the value.
  // SafetySupervisor validates the config it is given.
  void validate() const;
};

}  // namespace satyrr::robot::safety
