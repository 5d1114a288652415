#include "satyrr/robot/control/disturbance_observer.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "satyrr/common/field_check.hpp"
#include "satyrr/robot/control/wip_model.hpp"

namespace satyrr::robot::control {

void check_bandwidth_rule(const DisturbanceObserverConfig& c, double loop_period_s,
                          std::string_view field, const fields::RuleCheck& r) {
  r.require(2.0 * std::numbers::pi * c.bandwidth_hz * loop_period_s <= 0.5, field,
            "must keep 2 pi bandwidth_hz x loop period <= 0.5 (the discrete observer's margin)");
}

void DisturbanceObserverConfig::validate(double loop_period_s) const {
  const FieldCheck f("control.disturbance");
  fields::validate_fields(*this, f);
  check_bandwidth_rule(*this, loop_period_s, "bandwidth_hz",
                       fields::RuleCheck([&f](std::string_view field, const std::string& what) {
                         f.fail(field, what);
                       }));
}

DisturbanceObserver::DisturbanceObserver(const RobotModel& model,
                                         const DisturbanceObserverConfig& config,
                                         double loop_period_s)
    : model_(model), cfg_(config), gain_per_s_(2.0 * std::numbers::pi * config.bandwidth_hz) {
  model_.validate();
  cfg_.validate(loop_period_s);
}

void DisturbanceObserver::reset() noexcept {
  started_ = false;
  s_x_ = s_th_ = r_x_ = r_th_ = force_filtered_n_ = 0.0;
  last_rate_sample_ = 0;
  est_ = DisturbanceEstimate{};
}

const DisturbanceEstimate& DisturbanceObserver::update(const DisturbanceInput& in,
                                                       double dt_s) noexcept {
  const bool finite = std::isfinite(in.pitch_rad) && std::isfinite(in.pitch_rate_radps) &&
                      std::isfinite(in.xd_mps) && std::isfinite(in.height_m) &&
                      std::isfinite(in.wheel_torque_sum_nm) && std::isfinite(dt_s) && dt_s > 0.0;
  if (!cfg_.enabled || !in.valid || !finite) {
    reset();
    return est_;
  }
  const WipParams p = wip_params(model_, in.height_m);
  const double c = p.reaction;
  const double r = p.wheel_radius_m;
  const double L = p.pendulum_length_m;
  const double ml = p.m_l();
  const double sth = std::sin(in.pitch_rad);
  const double cth = std::cos(in.pitch_rad);
  // Generalised momentum p = M qd.
  const double p_x = p.m_x() * in.xd_mps + ml * cth * in.pitch_rate_radps;
  const double p_th = ml * cth * in.xd_mps + p.j_theta() * in.pitch_rate_radps;
  if (!started_) {
    started_ = true;
    s_x_ = p_x;
    s_th_ = p_th;
    r_x_ = r_th_ = force_filtered_n_ = 0.0;
    last_rate_sample_ = in.rate_sample_count;
  } else {
    const double u = in.wheel_torque_sum_nm / r;
    const double beta_x = u;
    const double beta_th =
        ml * p.gravity_mps2 * sth - ml * sth * in.pitch_rate_radps * in.xd_mps - c * r * u;
    s_x_ += dt_s * (beta_x + r_x_);
    s_th_ += dt_s * (beta_th + r_th_);
    if (in.rate_sample_count != last_rate_sample_) {  // p is current only with a new rate sample
      last_rate_sample_ = in.rate_sample_count;
      r_x_ = gain_per_s_ * (p_x - s_x_);
      r_th_ = gain_per_s_ * (p_th - s_th_);
    }
  }
  const double lever = c * r + L * cth;  // > 0 while upright (|th| < pi/2)
  const double force = lever > 1e-6 ? (c * r * r_x_ + r_th_) / lever : 0.0;
  if (cfg_.output_filter_hz > 0.0) {
    const double tau_s = 1.0 / (2.0 * std::numbers::pi * cfg_.output_filter_hz);
    force_filtered_n_ += dt_s / (dt_s + tau_s) * (force - force_filtered_n_);
  } else {
    force_filtered_n_ = force;
  }
  est_.valid = true;
  est_.body_force_n = std::clamp(force_filtered_n_, -cfg_.max_force_n, cfg_.max_force_n);
  est_.wheel_torque_residual_nm = r * (r_x_ - force);
  est_.residual_x_n = r_x_;
  est_.residual_pitch_nm = r_th_;
  est_.com_height_above_axle_m = L;
  return est_;
}

}  // namespace satyrr::robot::control
