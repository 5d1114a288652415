#include "satyrr/robot/control/reference_generator.hpp"

#include <algorithm>
#include <cmath>

namespace satyrr::robot::control {

namespace {

double sign(double v) { return v > 0.0 ? 1.0 : (v < 0.0 ? -1.0 : 0.0); }

bool finite(const TeleopSetpoint& c) {
  return std::isfinite(c.forward_velocity_mps) && std::isfinite(c.yaw_rate_radps) &&
         std::isfinite(c.tilt_des_rad) && std::isfinite(c.tilt_des_rate_radps) &&
         std::isfinite(c.tilt_des_accel_radps2);
}

// Moves `value` toward `target` by at most `step`; returns the change.
double slew(double& value, double target, double step) {
  const double d = std::clamp(target - value, -step, step);
  value += d;
  return d;
}

}  // namespace

ReferenceGenerator::ReferenceGenerator(const ControlConfig& config)
    : cfg_(config.reference),
      max_yaw_error_rad_(config.yaw.max_error_rad),
      wip_(wip_params(config.model, config.height.height_des_m)) {
  kappa_ = wip_.reaction * wip_.wheel_radius_m * wip_.m_x() / wip_.m_l();
  reset(0.0, 0.0);
}

void ReferenceGenerator::reset(double x_m, double yaw_rad) noexcept {
  ref_ = Reference{};
  ref_.x_m = x_m;
  ref_.yaw_rad = yaw_rad;
  ref_.speed_cap_mps = cfg_.top_speed_mps;
  velocity_target_mps_ = 0.0;
  yaw_rate_target_radps_ = 0.0;
  tilt_des_rad_ = 0.0;
  mode_ = TeleopMode::kStop;
  slewing_ = false;
}

ReferenceGenerator::Limits ReferenceGenerator::limits_of(const StopProfile& p) const noexcept {
  const auto pick = [](double v, double fallback) {
    return std::isfinite(v) && v > 0.0 ? v : fallback;
  };
  return {pick(p.decel_mps2, cfg_.accel_limit_mps2), pick(p.jerk_mps3, cfg_.jerk_limit_mps3)};
}

void ReferenceGenerator::velocity_slew(double target_mps, Limits lim, double dt_s,
                                       bool body_profile) noexcept {
  const double g = wip_.gravity_mps2;
  const double j = lim.jerk_mps3;
  if (!slewing_) {  // from rest or acceleration mode: the profile starts where the reference is
    profile_v_mps_ = ref_.xd_mps;
    body_v_mps_ = ref_.xd_mps;
    profile_a_mps2_ = ref_.xdd_mps2;
    jerk_out_mps3_ = 0.0;
    slewing_ = true;
  }
  // 1. The jerk-limited profile (profile_v_, profile_a_).
  const double e = target_mps - profile_v_mps_;
  double a = profile_a_mps2_;
  // Largest acceleration (toward the target) from which ramping |a| down to 0 at the jerk
  // limit still stops at the target: a^2 / 2j + 1.5 a dt <= |e| (discrete steps included).
  const double a_stop = j * (-1.5 * dt_s + std::sqrt(2.25 * dt_s * dt_s + 2.0 * std::abs(e) / j));
  const double a_goal = sign(e) * std::min(lim.accel_mps2, a_stop);
  slew(a, a_goal, j * dt_s);
  double v = profile_v_mps_ + a * dt_s;
  // Reached (or passed) the target: it stops there only when its acceleration can end within
  // one jerk-limited step. A command that steps back onto a profile still accelerating toward
  // it is passed and returned to at the jerk limit (overshoot about a^2 / 2j, never beyond a
  // command in force before): ending the acceleration at once stepped the jerk of the lagged
  // reference and put a snap impulse into the lean-acceleration feed-forward (one cycle of
  // saturated wheel torque in the harness, the axle speed thrown by 0.3-0.5 m/s).
  if ((target_mps - v) * e <= 0.0 && std::abs(profile_a_mps2_) <= j * dt_s) {
    v = target_mps;
    a = 0.0;
  }
  profile_v_mps_ = v;
  profile_a_mps2_ = a;
  // 2. The reference is its acceleration through a first-order lag (lean_smoothing_s): the
  //    jerk the lean rate follows, (1 + kappa) jerk / g, would otherwise step at every phase
  //    change of the profile, and a lean rate that steps asks for an impulse at the wheels (a
  //    stop's wheel speed jumped by 0.2-0.5 m/s). Lagged, jerk is continuous and the lean's
  //    acceleration (1 + kappa) snap / g is finite and goes into the feed-forward: the
  //    reference is a trajectory the model can follow. The lag delays the stop by ~tau.
  const double tau = cfg_.lean_smoothing_s;
  const double a_prev = ref_.xdd_mps2;
  double a_out = tau > 0.0 ? a_prev + (1.0 - std::exp(-dt_s / tau)) * (a - a_prev) : a;
  const bool settled = a == 0.0 && v == target_mps && std::abs(a_out) < 1e-9;
  if (settled) a_out = 0.0;
  const double jerk = (a_out - a_prev) / dt_s;
  const double snap = (jerk - jerk_out_mps3_) / dt_s;
  jerk_out_mps3_ = jerk;
  // 3. Stops and a lowered cap (body_profile): the profile is the body's (its CoM's) motion
  //    and the wheel runs L thd_ref behind it (v_com = v_wheel + L thd): a lean that builds
  //    up backward pushes the wheel ahead first, which the pendulum has to do anyway (its
  //    non-minimum phase), so the LQR is not asked to hold the wheel on the profile against
  //    the lean. Driving: the wheel follows the profile (it never exceeds the target).
  const double lean_rate = (1.0 + kappa_) * jerk / g;
  body_v_mps_ = settled ? target_mps : body_v_mps_ + a_out * dt_s;
  ref_.body_xd_mps = body_v_mps_;
  ref_.xd_mps = body_profile ? body_v_mps_ - wip_.pendulum_length_m * lean_rate : body_v_mps_;
  ref_.xdd_mps2 = a_out;
  tilt_des_rad_ = a_out / g;  // accEqn-consistent tilt, so a switch to acceleration mode is smooth
  ref_.tilt_rad = (1.0 + kappa_) * a_out / g;
  ref_.tilt_rate_radps = lean_rate;
  ref_.tilt_accel_radps2 = tau > 0.0 ? (1.0 + kappa_) * snap / g : 0.0;
}

void ReferenceGenerator::acceleration_step(const TeleopSetpoint& c, bool usable, double cap,
                                           Limits cap_lim, double dt_s) noexcept {
  if (std::abs(ref_.xd_mps) > cap + 1e-9) {  // the cap was lowered: come down smoothly
    velocity_slew(sign(ref_.xd_mps) * cap, cap_lim, dt_s, true);
    ref_.speed_capped = true;
    return;
  }
  slewing_ = false;
  double target = 0.0, rate_in = 0.0, acc_in = 0.0;
  if (usable) {
    target = std::clamp(c.tilt_des_rad, -cfg_.max_tilt_rad, cfg_.max_tilt_rad);
    if (target == c.tilt_des_rad) {
      rate_in = c.tilt_des_rate_radps;
      acc_in = c.tilt_des_accel_radps2;
    }
  }
  if (std::abs(ref_.xd_mps) >= cap - 1e-9 && target * ref_.xd_mps > 0.0) {  // at the cap
    target = rate_in = acc_in = 0.0;
    ref_.speed_capped = true;
  }
  double rate = 0.0, acc = 0.0;
  const double step = cfg_.tilt_rate_limit_radps * dt_s;
  const double diff = target - tilt_des_rad_;
  if (std::abs(diff) <= step) {
    tilt_des_rad_ = target;
    rate = rate_in;
    acc = acc_in;
  } else {
    tilt_des_rad_ += sign(diff) * step;
    rate = sign(diff) * cfg_.tilt_rate_limit_radps;
  }
  double xdd = acc_eqn_mps2(wip_, tilt_des_rad_, acc);
  double v = ref_.xd_mps + xdd * dt_s;
  if (std::abs(v) > cap) {
    v = sign(v) * cap;
    xdd = (v - ref_.xd_mps) / dt_s;
    ref_.speed_capped = true;
  }
  ref_.xd_mps = v;
  ref_.body_xd_mps = v;
  ref_.xdd_mps2 = xdd;
  ref_.tilt_rad = tilt_des_rad_ + kappa_ * xdd / wip_.gravity_mps2;
  ref_.tilt_rate_radps = (1.0 + kappa_) * rate;
  ref_.tilt_accel_radps2 = (1.0 + kappa_) * acc;
}

const Reference& ReferenceGenerator::update(const ReferenceCommand& c, double x_est_m,
                                            double yaw_est_rad, double dt_s) noexcept {
  if (!(dt_s > 0.0) || !std::isfinite(dt_s)) return ref_;
  const bool usable = c.valid && finite(c.setpoint);
  // NaN and caps <= 0 hold the reference at 0; +inf adds no cap.
  const double cap =
      std::isnan(c.speed_cap_mps) ? 0.0 : std::clamp(c.speed_cap_mps, 0.0, cfg_.top_speed_mps);
  ref_.speed_cap_mps = cap;
  ref_.speed_capped = false;
  if (usable) mode_ = c.setpoint.mode;
  const Limits velocity_lim{cfg_.accel_limit_mps2, cfg_.jerk_limit_mps3};
  const Limits profile_lim = limits_of(c.profile);
  const bool stopping = c.stop || mode_ == TeleopMode::kStop;

  if (stopping) {
    velocity_target_mps_ = 0.0;
    velocity_slew(0.0, c.stop ? profile_lim : velocity_lim, dt_s, c.stop);
  } else if (mode_ == TeleopMode::kVelocity) {
    if (usable) velocity_target_mps_ = c.setpoint.forward_velocity_mps;
    const double target = std::clamp(velocity_target_mps_, -cap, cap);
    // Coming down to a lowered cap: the supervisor's profile; else the velocity-mode limits.
    const bool above_cap = std::abs(ref_.xd_mps) > cap + 1e-9 && target * ref_.xd_mps >= 0.0 &&
                           std::abs(target) < std::abs(ref_.xd_mps);
    velocity_slew(target, above_cap ? profile_lim : velocity_lim, dt_s, above_cap);
    ref_.speed_capped = target != velocity_target_mps_ && std::abs(ref_.xd_mps) >= cap - 1e-9;
  } else {
    acceleration_step(c.setpoint, usable, cap, profile_lim, dt_s);
    velocity_target_mps_ = ref_.xd_mps;
  }
  ref_.x_m += ref_.xd_mps * dt_s;
  // While a stop ramps down, x_des rides with the estimate (the ramp is tracked in velocity
  // and lean, not in position: a robot that overshot at the start would otherwise be held
  // back for the whole ramp and then creep forward to x_des); once stopped, the stop window
  // holds it in place.
  const double window_m = !stopping            ? cfg_.max_position_error_m
                          : ref_.xd_mps != 0.0 ? 0.0
                                               : cfg_.stop_max_position_error_m;
  ref_.x_m = std::clamp(ref_.x_m, x_est_m - window_m, x_est_m + window_m);

  if (stopping) {
    yaw_rate_target_radps_ = 0.0;
  } else if (usable) {
    yaw_rate_target_radps_ =
        std::clamp(c.setpoint.yaw_rate_radps, -cfg_.max_yaw_rate_radps, cfg_.max_yaw_rate_radps);
  }
  slew(ref_.yaw_rate_radps, yaw_rate_target_radps_, cfg_.yaw_accel_limit_radps2 * dt_s);
  ref_.yaw_rad += ref_.yaw_rate_radps * dt_s;
  ref_.yaw_rad =
      std::clamp(ref_.yaw_rad, yaw_est_rad - max_yaw_error_rad_, yaw_est_rad + max_yaw_error_rad_);
  return ref_;
}

}  // namespace satyrr::robot::control
