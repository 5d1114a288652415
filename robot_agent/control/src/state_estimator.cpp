#include "satyrr/robot/control/state_estimator.hpp"

#include <algorithm>

namespace satyrr::robot::control {

StateEstimator::StateEstimator(const ControlConfig& config)
    : model_(config.model), cfg_(config.estimator) {}

void StateEstimator::reset() noexcept {
  est_ = StateEstimate{};
  origin_set_ = false;
}

const StateEstimate& StateEstimator::update(const MotorSetReading& motors, const ImuSample& imu,
                                            std::int64_t now_mono_ns) noexcept {
  const auto& wl = motors.motors[index(Motor::kWheelLeft)];
  const auto& wr = motors.motors[index(Motor::kWheelRight)];
  const double r = model_.wheel_radius_m;

  if (imu.valid) {
    est_.valid = true;
    est_.imu_age_s =
        std::max(0.0, static_cast<double>(now_mono_ns - imu.sample_stamp_mono_ns) * 1e-9);
    est_.imu_stale = est_.imu_age_s > cfg_.imu_max_age_s;
    const double extrapolate_s =
        cfg_.extrapolate_pitch ? std::min(est_.imu_age_s, cfg_.imu_max_age_s) : 0.0;
    est_.pitch_rate_radps = imu.pitch_rate_radps;
    est_.pitch_rad = imu.pitch_rad + imu.pitch_rate_radps * extrapolate_s;
  } else {
    est_.imu_stale = true;  // keep the last pitch; the supervisor decides
  }

  const double psi = 0.5 * (wl.position_rad + wr.position_rad);
  const double psid = 0.5 * (wl.velocity_radps + wr.velocity_radps);
  const double x_abs = r * (psi + est_.pitch_rad);
  const double yaw_abs = r / model_.wheel_separation_m * (wr.position_rad - wl.position_rad);
  if (!origin_set_ && est_.valid) {
    x0_m_ = x_abs;
    yaw0_rad_ = yaw_abs;
    origin_set_ = true;
  }
  est_.x_m = x_abs - x0_m_;
  est_.xd_mps = r * (psid + est_.pitch_rate_radps);
  est_.yaw_rad = yaw_abs - yaw0_rad_;
  est_.yaw_rate_radps = r / model_.wheel_separation_m * (wr.velocity_radps - wl.velocity_radps);

  double h = 0.0, hd = 0.0;
  for (std::size_t leg = 0; leg < 2; ++leg) {
    const auto& hip = motors.motors[leg == 0 ? index(Motor::kHipLeft) : index(Motor::kHipRight)];
    est_.hip_angle_rad[leg] = hip.position_rad;
    est_.hip_rate_radps[leg] = hip.velocity_radps;
    h += 0.5 * leg_height_m(model_, hip.position_rad);
    hd += 0.5 * leg_jacobian_m_per_rad(model_, hip.position_rad) * hip.velocity_radps;
  }
  est_.height_m = h;
  est_.height_rate_mps = hd;
  return est_;
}

}  // namespace satyrr::robot::control
