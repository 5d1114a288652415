#pragma once
// Thresholds of the safety supervisor (section `safety:` of robot.yaml, parsed by
// satyrr::robot_safety_config: satyrr/robot/safety/safety_config_yaml.hpp). Defaults are for
// the 833 Hz robot loop (1.2 ms step) talking to a 1 kHz HMI stream. Each key is written
// once, in the field tables at the end of this file (key, member, range, why: the YAML
// reader, validate() and the generated example walk them; satyrr/common/config_fields.hpp);
// the member initialisers are the defaults.
#include <string>

#include "satyrr/common/config_fields.hpp"
#include "satyrr/common/range.hpp"

namespace satyrr::robot::safety {

enum class ArmTrigger { kRisingEdge, kHold };

// IDLE -> BALANCING: by itself once the controller is ready (simulation only), or only on
// the operator's explicit enable (OperatorControl.enable_count; refused otherwise with real
// motors by the robot's config loader).
enum class BalanceStart { kAutomatic, kOperatorEnable };

struct ArmConfig {
  ArmTrigger trigger = ArmTrigger::kRisingEdge;
  double hold_s = 0.5;                     // kHold: arm_request held this long
  double max_forward_velocity_mps = 0.05;  // |command| below these to arm
  double max_yaw_rate_radps = 0.1;
  double max_tilt_rad = 0.02;  // acceleration mode: operator standing upright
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

inline constexpr fields::Named<ArmTrigger> kArmTriggerNames[] = {
    {"rising_edge", ArmTrigger::kRisingEdge}, {"hold", ArmTrigger::kHold}};
inline constexpr fields::Named<BalanceStart> kBalanceStartNames[] = {
    {"operator_enable", BalanceStart::kOperatorEnable}, {"automatic", BalanceStart::kAutomatic}};

template <class V, fields::Of<ArmConfig> C>
void visit_fields(V& v, C& c) {
  v.choice("trigger", c.trigger, kArmTriggerNames,
           "a rising edge of arm_request (false, then true): a button stuck or held through a "
           "link loss never re-arms by itself");
  v.number("hold_s", c.hold_s, Range::closed(0.05, 10.0),
           "trigger hold: held this long, deliberate but not annoying");
  v.number("max_forward_velocity_mps", c.max_forward_velocity_mps, Range::positive(),
           "|command| below this to arm: below what the operator feels, arming never moves");
  v.number("max_yaw_rate_radps", c.max_yaw_rate_radps, Range::positive(),
           "0.1 rad/s ~ 6 deg/s: a barely perceptible turn");
  v.number("max_tilt_rad", c.max_tilt_rad, Range::positive(),
           "acceleration mode: desired tilt within ~1 deg, the operator stands upright");
  v.number("max_tilt_rate_radps", c.max_tilt_rate_radps, Range::positive(),
           "acceleration mode: the tilt is not changing");
}

template <class V, fields::Of<CommandLimits> C>
void visit_fields(V& v, C& c) {
  v.number("forward_velocity_mps", c.forward_velocity_mps, Range::positive(),
           "absurd, not merely fast: top speed 1.4 m/s (paper); beyond 2 m/s a broken sender");
  v.number("yaw_rate_radps", c.yaw_rate_radps, Range::positive(), "twice a brisk in-place turn");
  v.number("tilt_rad", c.tilt_rad, Range::closed(0.0, 1.5),
           "20 deg desired tilt: the acceleration mapping saturates well below");
  v.number("tilt_rate_radps", c.tilt_rate_radps, Range::positive(),
           "derivatives differentiated on the HMI are noisy: generous bounds");
  v.number("tilt_accel_radps2", c.tilt_accel_radps2, Range::positive(),
           "derivatives differentiated on the HMI are noisy: generous bounds");
}

template <class V, fields::Of<SafetyConfig> C>
void visit_fields(V& v, C& c) {
  v.number("command_stale_s", c.command_stale_s, Range::closed(0.005, 5.0),
           "83 robot steps, 100 HMI commands missing; at 1.4 m/s only 0.14 m blind");
  v.number("session_timeout_s", c.session_timeout_s, Range::closed(0.01, 60.0),
           "control passes to another HMI session after this silence (10x the stale deadline)");
  v.number("degrade_loss_percent", c.degrade_loss_percent, Range::closed(0.0, 100.0),
           "degrade when 1 in 5 commands is lost in the link monitor's window");
  v.number("degrade_latency_p99_ms", c.degrade_latency_p99_ms, Range::positive(),
           "or the p99 latency exceeds 40 ms: the lean-to-motion loop gets noticeably laggy");
  v.number("degrade_latency_hold_s", c.degrade_latency_hold_s, Range::closed(0.0, 60.0),
           "p99 above the threshold this long: > link.window_s + publish period + longest "
           "tolerated stall, so one stall never degrades (SAFETY.md)");
  v.number("recover_loss_percent", c.recover_loss_percent, Range::closed(0.0, 100.0),
           "hysteresis: recover only well below, so a hovering link does not toggle the cap");
  v.number("recover_latency_p99_ms", c.recover_latency_p99_ms, Range::positive(),
           "hysteresis: recover only well below degrade_latency_p99_ms");
  v.number("recover_hold_s", c.recover_hold_s, Range::closed(0.0, 60.0),
           "below both recover thresholds this long to recover");
  v.number("degraded_speed_cap_mps", c.degraded_speed_cap_mps, Range::positive(),
           "DEGRADED's cap: walking pace, stoppable in 1 s; 0 refused (stopping is SAFE_STOP's)");
  v.number("safe_stop_decel_mps2", c.safe_stop_decel_mps2, Range::closed(0.1, 5.0),
           "~0.1 rad of lean (a/g), gentle for the balance controller; 1 m/s: 1.5 s, 0.75 m");
  v.number("safe_stop_jerk_mps3", c.safe_stop_jerk_mps3, Range::closed(0.1, 50.0),
           "the velocity mode's: the lean builds over 0.5 s");
  v.number("estop_decel_mps2", c.estop_decel_mps2, Range::closed(0.1, 5.0),
           "firmer (~0.25 rad lean), well inside what the LQR recovers; 1 m/s: 0.75 s, 0.375 m");
  v.number("estop_jerk_mps3", c.estop_jerk_mps3, Range::closed(0.1, 50.0),
           "reaches the e-stop deceleration in 0.25 s");
  v.number("estop_max_stop_s", c.estop_max_stop_s, Range::closed(0.0, 8.0),
           "settle then cut: damped after this at the latest; <= 8 s, within systemd's "
           "TimeoutStopSec (10 s)");
  v.number("standstill_speed_mps", c.standstill_speed_mps, Range::positive(),
           "standing still below this (the issue's stop criterion)");
  v.number("imu_stale_s", c.imu_stale_s, Range::closed(0.001, 1.0),
           "VN-100 at 200 Hz: 10 periods missing, then the pitch estimate drifts too fast");
  v.number("torque_limit_hold_s", c.torque_limit_hold_s, Range::closed(0.0, 10.0),
           "saturated this long (417 steps) is not a transient: the controller lost authority");
  v.number("speed_limit_hold_s", c.speed_limit_hold_s, Range::closed(0.0, 10.0),
           "as torque_limit_hold_s, for the motor speed limit");
  v.number("fault_clear_hold_s", c.fault_clear_hold_s, Range::closed(0.0, 60.0),
           "a fault or fall gone this long before IDLE: a flickering device does not cycle");
  v.number("upright_hold_s", c.upright_hold_s, Range::closed(0.0, 60.0),
           "FALLEN -> IDLE only once not fallen this long");
  v.number("operator_checkin_timeout_s", c.operator_checkin_timeout_s, Range::closed(0.2, 5.0),
           "e-stop check-in: 10 missing OperatorControl periods (0.05 s); >= 2 of the slowest");
  v.choice("balance_start", c.balance_start, kBalanceStartNames,
           "restart is not re-enable: operator_enable (the only choice with real motors) needs "
           "the operator's enable; automatic is for the simulated robot");
  v.section("arm", c.arm, "arming: only near standstill, on a deliberate request");
  v.section("command_limits", c.command_limits,
            "beyond these a command is absurd: rejected, SAFE_STOP (kCommandOutOfRange)");
  v.string("latch_file", c.latch_file, "the e-stop latch persists here",
           {.non_empty_why = "must not be empty (the e-stop latch must persist)",
            .path_relative_to_file = true});
  v.boolean("latch_store_required", c.latch_store_required,
            "fail safe: a missing or unreadable latch file means latched, a failed save refuses "
            "arming; false only in simulation profiles");
}

// Hysteresis, caps below the absurd limits, stale before the session passes, arming near
// standstill.
void check_rules(const SafetyConfig& c, const fields::RuleCheck& r);

}  // namespace satyrr::robot::safety
