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
}

void ReferenceGenerator::velocity_slew(double target_mps, double dt_s) noexcept {
  const double g = wip_.gravity_mps2;
  const double j = cfg_.jerk_limit_mps3;
  const double e = target_mps - ref_.xd_mps;
  double a = ref_.xdd_mps2;
  // Largest acceleration (toward the target) from which ramping |a| down to 0 at the jerk
  // limit still stops at the target: a^2 / 2j + 1.5 a dt <= |e| (discrete steps included).
  const double a_stop = j * (-1.5 * dt_s + std::sqrt(2.25 * dt_s * dt_s + 2.0 * std::abs(e) / j));
  const double a_goal = sign(e) * std::min(cfg_.accel_limit_mps2, a_stop);
  const double da = slew(a, a_goal, j * dt_s);
  double v = ref_.xd_mps + a * dt_s;
  double jerk = da / dt_s;
  if ((target_mps - v) * e <= 0.0) {  // reached (or passed) the target
    v = target_mps;
    jerk = -a / dt_s;
    a = 0.0;
  }
  ref_.xd_mps = v;
  ref_.xdd_mps2 = a;
  tilt_des_rad_ = a / g;  // accEqn-consistent tilt, so a switch to acceleration mode is smooth
  ref_.tilt_rad = (1.0 + kappa_) * a / g;
  ref_.tilt_rate_radps = (1.0 + kappa_) * jerk / g;
  ref_.tilt_accel_radps2 = 0.0;
}

void ReferenceGenerator::acceleration_step(const TeleopSetpoint& c, bool usable, double cap,
                                           double dt_s) noexcept {
  if (std::abs(ref_.xd_mps) > cap + 1e-9) {  // the cap was lowered: come down smoothly
    velocity_slew(sign(ref_.xd_mps) * cap, dt_s);
    ref_.speed_capped = true;
    return;
  }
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
  ref_.xdd_mps2 = xdd;
  ref_.tilt_rad = tilt_des_rad_ + kappa_ * xdd / wip_.gravity_mps2;
  ref_.tilt_rate_radps = (1.0 + kappa_) * rate;
  ref_.tilt_accel_radps2 = (1.0 + kappa_) * acc;
}

const Reference& ReferenceGenerator::update(const ReferenceCommand& c, double x_est_m,
                                            double yaw_est_rad, double dt_s) noexcept {
  if (!(dt_s > 0.0) || !std::isfinite(dt_s)) return ref_;
  const bool usable = c.valid && finite(c.setpoint);
  double cap = cfg_.top_speed_mps;
  if (std::isfinite(c.speed_cap_mps) && c.speed_cap_mps > 0.0) cap = std::min(cap, c.speed_cap_mps);
  ref_.speed_cap_mps = cap;
  ref_.speed_capped = false;
  if (usable) mode_ = c.setpoint.mode;

  switch (mode_) {
    case TeleopMode::kStop:
      velocity_target_mps_ = 0.0;
      velocity_slew(0.0, dt_s);
      break;
    case TeleopMode::kVelocity: {
      if (usable) velocity_target_mps_ = c.setpoint.forward_velocity_mps;
      const double target = std::clamp(velocity_target_mps_, -cap, cap);
      velocity_slew(target, dt_s);
      ref_.speed_capped = target != velocity_target_mps_ && std::abs(ref_.xd_mps) >= cap - 1e-9;
      break;
    }
    case TeleopMode::kAcceleration:
      acceleration_step(c.setpoint, usable, cap, dt_s);
      velocity_target_mps_ = ref_.xd_mps;
      break;
  }
  ref_.x_m += ref_.xd_mps * dt_s;
  const double window_m = mode_ == TeleopMode::kStop ? cfg_.stop_max_position_error_m : cfg_.max_position_error_m;
  ref_.x_m = std::clamp(ref_.x_m, x_est_m - window_m, x_est_m + window_m);

  if (mode_ == TeleopMode::kStop) {
    yaw_rate_target_radps_ = 0.0;
  } else if (usable) {
    yaw_rate_target_radps_ = std::clamp(c.setpoint.yaw_rate_radps, -cfg_.max_yaw_rate_radps, cfg_.max_yaw_rate_radps);
  }
  slew(ref_.yaw_rate_radps, yaw_rate_target_radps_, cfg_.yaw_accel_limit_radps2 * dt_s);
  ref_.yaw_rad += ref_.yaw_rate_radps * dt_s;
  ref_.yaw_rad = std::clamp(ref_.yaw_rad, yaw_est_rad - max_yaw_error_rad_, yaw_est_rad + max_yaw_error_rad_);
  return ref_;
}

}  // namespace satyrr::robot::control
