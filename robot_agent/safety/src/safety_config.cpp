#include "satyrr/robot/safety/safety_config.hpp"

#include "satyrr/common/field_check.hpp"

namespace satyrr::robot::safety {

void SafetyConfig::validate() const {
  const FieldCheck f("safety");
  f.range("command_stale_s", command_stale_s, Range::closed(0.005, 5.0));
  f.range("session_timeout_s", session_timeout_s, Range::closed(0.01, 60.0));
  f.range("degrade_loss_percent", degrade_loss_percent, Range::closed(0.0, 100.0));
  f.range("degrade_latency_p99_ms", degrade_latency_p99_ms, Range::positive());
  f.range("degrade_latency_hold_s", degrade_latency_hold_s, Range::closed(0.0, 60.0));
  f.range("recover_loss_percent", recover_loss_percent, Range::closed(0.0, 100.0));
  f.range("recover_latency_p99_ms", recover_latency_p99_ms, Range::positive());
  f.range("recover_hold_s", recover_hold_s, Range::closed(0.0, 60.0));
  f.range("degraded_speed_cap_mps", degraded_speed_cap_mps, Range::positive());
  f.range("safe_stop_decel_mps2", safe_stop_decel_mps2, Range::closed(0.1, 5.0));
  f.range("safe_stop_jerk_mps3", safe_stop_jerk_mps3, Range::closed(0.1, 50.0));
  f.range("estop_decel_mps2", estop_decel_mps2, Range::closed(0.1, 5.0));
  f.range("estop_jerk_mps3", estop_jerk_mps3, Range::closed(0.1, 50.0));
  f.range("estop_max_stop_s", estop_max_stop_s, Range::closed(0.0, 8.0));
  f.range("standstill_speed_mps", standstill_speed_mps, Range::positive());
  f.range("imu_stale_s", imu_stale_s, Range::closed(0.001, 1.0));
  f.range("torque_limit_hold_s", torque_limit_hold_s, Range::closed(0.0, 10.0));
  f.range("speed_limit_hold_s", speed_limit_hold_s, Range::closed(0.0, 10.0));
  f.range("fault_clear_hold_s", fault_clear_hold_s, Range::closed(0.0, 60.0));
  f.range("upright_hold_s", upright_hold_s, Range::closed(0.0, 60.0));
  f.range("operator_checkin_timeout_s", operator_checkin_timeout_s, Range::closed(0.2, 5.0));

  const FieldCheck a = f.at("arm");
  a.range("hold_s", arm.hold_s, Range::closed(0.05, 10.0));
  a.range("max_forward_velocity_mps", arm.max_forward_velocity_mps, Range::positive());
  a.range("max_yaw_rate_radps", arm.max_yaw_rate_radps, Range::positive());
  a.range("max_tilt_rad", arm.max_tilt_rad, Range::positive());
  a.range("max_tilt_rate_radps", arm.max_tilt_rate_radps, Range::positive());

  const FieldCheck l = f.at("command_limits");
  l.range("forward_velocity_mps", command_limits.forward_velocity_mps, Range::positive());
  l.range("yaw_rate_radps", command_limits.yaw_rate_radps, Range::positive());
  l.range("tilt_rad", command_limits.tilt_rad, Range::closed(0.0, 1.5));
  l.range("tilt_rate_radps", command_limits.tilt_rate_radps, Range::positive());
  l.range("tilt_accel_radps2", command_limits.tilt_accel_radps2, Range::positive());

  f.require(!latch_file.empty(), "latch_file", "must not be empty (the e-stop latch must persist)");
  f.require(recover_loss_percent < degrade_loss_percent, "recover_loss_percent",
            "must be below degrade_loss_percent (hysteresis)");
  f.require(recover_latency_p99_ms < degrade_latency_p99_ms, "recover_latency_p99_ms",
            "must be below degrade_latency_p99_ms (hysteresis)");
  f.require(degraded_speed_cap_mps < command_limits.forward_velocity_mps, "degraded_speed_cap_mps",
            "must be below command_limits.forward_velocity_mps");
  f.require(command_stale_s < session_timeout_s, "session_timeout_s",
            "must exceed command_stale_s (safe-stop before control passes)");
  f.require(arm.max_forward_velocity_mps <= standstill_speed_mps * 10.0 &&
                arm.max_forward_velocity_mps < command_limits.forward_velocity_mps,
            "arm", "max_forward_velocity_mps must be near zero (<= 10x standstill_speed_mps)");
}

}  // namespace satyrr::robot::safety
