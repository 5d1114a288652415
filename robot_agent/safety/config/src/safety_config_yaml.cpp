#include "satyrr/robot/safety/safety_config_yaml.hpp"

#include <filesystem>

namespace satyrr::robot::safety {
namespace {

using config::ConfigSection;
using config::Range;

ArmConfig parse_arm(ConfigSection s) {
  ArmConfig a;
  // A rising edge of arm_request (false seen, then true) is the default: a button stuck
  // or held through a link loss can never re-arm the robot by itself.
  const std::string trig = s.choice("trigger", "rising_edge", {"rising_edge", "hold"});
  a.trigger = trig == "hold" ? ArmTrigger::kHold : ArmTrigger::kRisingEdge;
  // 0.5 s of continuous hold: long enough to be deliberate, short enough not to annoy.
  a.hold_s = s.number("hold_s", a.hold_s, Range::closed(0.05, 10.0));
  // Near zero: 0.05 m/s is below what the operator can feel; arming never starts motion.
  a.max_forward_velocity_mps = s.number("max_forward_velocity_mps", a.max_forward_velocity_mps, Range::positive());
  // 0.1 rad/s ~ 6 deg/s: a barely perceptible turn.
  a.max_yaw_rate_radps = s.number("max_yaw_rate_radps", a.max_yaw_rate_radps, Range::positive());
  // Acceleration mode: desired tilt within ~1 deg, i.e. the operator stands upright.
  a.max_tilt_rad = s.number("max_tilt_rad", a.max_tilt_rad, Range::positive());
  a.max_tilt_rate_radps = s.number("max_tilt_rate_radps", a.max_tilt_rate_radps, Range::positive());
  s.finish();
  return a;
}

CommandLimits parse_limits(ConfigSection s) {
  CommandLimits l;
  // Absurd, not merely fast: the robot's top speed is 1.4 m/s (paper), the reference
  // generator clamps to the speed cap; a value beyond 2 m/s means a broken sender.
  l.forward_velocity_mps = s.number("forward_velocity_mps", l.forward_velocity_mps, Range::positive());
  // 4 rad/s: twice a brisk in-place turn.
  l.yaw_rate_radps = s.number("yaw_rate_radps", l.yaw_rate_radps, Range::positive());
  // 20 deg desired tilt: the acceleration mapping saturates well below.
  l.tilt_rad = s.number("tilt_rad", l.tilt_rad, Range::closed(0.0, 1.5));
  // Derivatives differentiated on the HMI are noisy: generous bounds.
  l.tilt_rate_radps = s.number("tilt_rate_radps", l.tilt_rate_radps, Range::positive());
  l.tilt_accel_radps2 = s.number("tilt_accel_radps2", l.tilt_accel_radps2, Range::positive());
  s.finish();
  return l;
}

}  // namespace

SafetyConfig parse_safety_config(ConfigSection s) {
  SafetyConfig c;
  // 0.1 s = 83 robot steps = 100 HMI commands missing: far beyond a normal loss run, and
  // at 1.4 m/s the robot travels only 0.14 m blind before the ramp starts.
  c.command_stale_s = s.number("command_stale_s", c.command_stale_s, Range::closed(0.005, 5.0));
  // Control passes to another HMI session only after 1 s of silence: 10x the stale
  // deadline, so a brief outage never hands the robot to somebody else.
  c.session_timeout_s = s.number("session_timeout_s", c.session_timeout_s, Range::closed(0.01, 60.0));
  // Degrade when 1 in 5 commands is lost in the monitor's window, or the p99 latency
  // exceeds 40 ms (the operator's lean-to-motion loop becomes noticeably laggy).
  c.degrade_loss_percent = s.number("degrade_loss_percent", c.degrade_loss_percent, Range::closed(0.0, 100.0));
  c.degrade_latency_p99_ms = s.number("degrade_latency_p99_ms", c.degrade_latency_p99_ms, Range::positive());
  // The p99 is the link monitor's over its window (link.window_s, and only once the window
  // holds link.latency_min_samples): it must stay above the threshold this long. One stall
  // of d seconds lifts the window p99 for at most d + window_s + publish_period_s (0.1 s),
  // so a hold above window_s + publish_period_s + the longest stall to tolerate (command_stale_s:
  // longer ones safe-stop anyway) never degrades on a single stall. 2.5 s suits the
  // default 2 s window; the robot configs use a 1 s window and 1.5 s.
  c.degrade_latency_hold_s = s.number("degrade_latency_hold_s", c.degrade_latency_hold_s, Range::closed(0.0, 60.0));
  // Hysteresis: recover only well below (10 %, 25 ms) and for 1 s, so a link that hovers
  // at the threshold does not toggle the speed cap at loop rate.
  c.recover_loss_percent = s.number("recover_loss_percent", c.recover_loss_percent, Range::closed(0.0, 100.0));
  c.recover_latency_p99_ms = s.number("recover_latency_p99_ms", c.recover_latency_p99_ms, Range::positive());
  c.recover_hold_s = s.number("recover_hold_s", c.recover_hold_s, Range::closed(0.0, 60.0));
  // The top speed (1.4 m/s, the paper's) is control.reference.top_speed_mps of the model
  // file: one cap per concern. 0.5 m/s: walking pace, stoppable in 1 s at the safe-stop
  // profile. 0 is refused (a DEGRADED robot that may not move is SAFE_STOP's job).
  c.degraded_speed_cap_mps = s.number("degraded_speed_cap_mps", c.degraded_speed_cap_mps, Range::positive());
  // 1 m/s^2 needs ~0.1 rad of lean (a/g): gentle for the balance controller. Jerk 2 m/s^3
  // (the velocity mode's): the lean builds over 0.5 s. From 1 m/s: 1.5 s, 0.75 m.
  c.safe_stop_decel_mps2 = s.number("safe_stop_decel_mps2", c.safe_stop_decel_mps2, Range::closed(0.1, 5.0));
  c.safe_stop_jerk_mps3 = s.number("safe_stop_jerk_mps3", c.safe_stop_jerk_mps3, Range::closed(0.1, 50.0));
  // E-stop is firmer (~0.25 rad lean), still well inside what the LQR recovers from; jerk
  // 8 m/s^3 reaches it in 0.25 s. From 1 m/s: 0.75 s, 0.375 m.
  c.estop_decel_mps2 = s.number("estop_decel_mps2", c.estop_decel_mps2, Range::closed(0.1, 5.0));
  c.estop_jerk_mps3 = s.number("estop_jerk_mps3", c.estop_jerk_mps3, Range::closed(0.1, 50.0));
  // Settle then cut takes ~0.9 s to stop from 1.4 m/s, ~0.8 s to lower (0.12 m at
  // control.height.max_rate_mps) and a few tenths to settle: damp after 4 s regardless
  // (the stop is not converging). At most 8 s: a SIGTERM's stop must end well within
  // systemd's TimeoutStopSec (10 s).
  c.estop_max_stop_s = s.number("estop_max_stop_s", c.estop_max_stop_s, Range::closed(0.0, 8.0));
  // Standing still: below 0.05 m/s (the stop criterion).
  c.standstill_speed_mps = s.number("standstill_speed_mps", c.standstill_speed_mps, Range::positive());
  // VN-100 at 200 Hz: 5 ms period, 10 periods missing = stale (the pitch estimate then
  // drifts faster than the LQR tolerates).
  c.imu_stale_s = s.number("imu_stale_s", c.imu_stale_s, Range::closed(0.001, 1.0));
  // Saturation for 0.5 s (417 steps) is not a transient: the controller has lost authority.
  c.torque_limit_hold_s = s.number("torque_limit_hold_s", c.torque_limit_hold_s, Range::closed(0.0, 10.0));
  c.speed_limit_hold_s = s.number("speed_limit_hold_s", c.speed_limit_hold_s, Range::closed(0.0, 10.0));
  // A fault (or a fall) must be gone for 1 s before the supervisor returns to IDLE, so a
  // flickering device does not cycle the state; re-balancing and arming still follow.
  c.fault_clear_hold_s = s.number("fault_clear_hold_s", c.fault_clear_hold_s, Range::closed(0.0, 60.0));
  c.upright_hold_s = s.number("upright_hold_s", c.upright_hold_s, Range::closed(0.0, 60.0));
  // E-stop check-in (as Spot's e-stop endpoint): the HMI re-publishes OperatorControl every
  // operator.checkin_period_s (0.05 s, at least every 0.1 s), so 0.5 s is 10 missing
  // check-ins (5 at the slowest HMI period): a reliable topic repairs single losses well
  // within it, and a frozen or cut-off HMI stops the robot in half a second even when its
  // command stream still flows. At least 0.2 s (2 periods of the slowest HMI).
  c.operator_checkin_timeout_s =
      s.number("operator_checkin_timeout_s", c.operator_checkin_timeout_s, Range::closed(0.2, 5.0));
  // Restart is not re-enable: with operator_enable (the default, and the only choice with
  // real motors) IDLE -> BALANCING needs the operator's explicit enable; automatic is for
  // the simulated robot.
  const std::string start = s.choice("balance_start", "operator_enable", {"operator_enable", "automatic"});
  c.balance_start = start == "automatic" ? BalanceStart::kAutomatic : BalanceStart::kOperatorEnable;
  c.arm = parse_arm(s.section("arm"));
  c.command_limits = parse_limits(s.section("command_limits"));
  std::string latch = s.string("latch_file", c.latch_file);
  if (latch.empty()) s.fail("latch_file", "must not be empty (the e-stop latch must persist)");
  std::filesystem::path p(latch);
  if (p.is_relative()) {
    const auto dir = std::filesystem::path(s.file()).parent_path();
    if (!dir.empty()) p = dir / p;
  }
  c.latch_file = p.string();
  // Fail safe by default: a missing, corrupt or unreadable latch file means latched, and a
  // latch that cannot be saved refuses arming. Only a simulation profile may say false.
  c.latch_store_required = s.boolean("latch_store_required", c.latch_store_required);

  if (c.recover_loss_percent >= c.degrade_loss_percent)
    s.fail("recover_loss_percent", "must be below degrade_loss_percent (hysteresis)");
  if (c.recover_latency_p99_ms >= c.degrade_latency_p99_ms)
    s.fail("recover_latency_p99_ms", "must be below degrade_latency_p99_ms (hysteresis)");
  if (c.degraded_speed_cap_mps >= c.command_limits.forward_velocity_mps)
    s.fail("degraded_speed_cap_mps", "must be below command_limits.forward_velocity_mps");
  if (c.command_stale_s >= c.session_timeout_s)
    s.fail("session_timeout_s", "must exceed command_stale_s (safe-stop before control passes)");
  if (c.arm.max_forward_velocity_mps > c.standstill_speed_mps * 10.0 ||
      c.arm.max_forward_velocity_mps >= c.command_limits.forward_velocity_mps)
    s.fail("arm", "max_forward_velocity_mps must be near zero (<= 10x standstill_speed_mps)");
  s.finish();
  return config::validated(s, c);
}

}  // namespace satyrr::robot::safety
