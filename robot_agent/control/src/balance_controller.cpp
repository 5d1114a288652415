#include "satyrr/robot/control/balance_controller.hpp"

#include <algorithm>
#include <cmath>

#include "satyrr/robot/control/height_yaw_pd.hpp"

namespace satyrr::robot::control {
namespace {
// Setup: a config built in code is checked like a parsed one before the gain is designed.
const ControlConfig& validated(const ControlConfig& c) {
  c.validate();
  return c;
}
}  // namespace

BalanceController::BalanceController(const ControlConfig& config)
    : cfg_(validated(config)),
      gain_(design_balance_gain(config)),
      schedule_(design_balance_gain_schedule(config)),
      height_ref_m_(config.height.height_des_m),
      estimator_(config),
      reference_(config),
      disturbance_(config.model, config.disturbance, config.loop_period_s) {}

void BalanceController::reset() noexcept {
  estimator_.reset();
  reference_.reset(0.0, 0.0);
  disturbance_.reset();
  height_ref_m_ = cfg_.height.height_des_m;
  fallen_ = false;
}

double BalanceController::limit_torque(double tau_nm, double limit_nm, double speed_radps,
                                       bool& saturated, bool& speed_limited) const noexcept {
  double tau = tau_nm;
  if (std::abs(tau) > limit_nm) {
    tau = std::copysign(limit_nm, tau);
    saturated = true;
  }
  // Torque that drives the motor further beyond 90 % of the speed limit is derated to 0.
  const double vmax = cfg_.limits.speed_limit_radps;
  const double knee = 0.9 * vmax;
  if (tau * speed_radps > 0.0 && std::abs(speed_radps) > knee) {
    const double scale = std::clamp((vmax - std::abs(speed_radps)) / (vmax - knee), 0.0, 1.0);
    tau *= scale;
    speed_limited = true;
  }
  return tau;
}

void BalanceController::damping_command(ControlOutput& out) const noexcept {
  for (auto& m : out.command.motors) {
    m = MotorCommand{};
    m.kd_nm_s_per_rad = cfg_.fall.damping_kd_nm_s_per_rad;
  }
  out.status.wheel_torque_nm = {0.0, 0.0};
  out.status.hip_torque_nm = {0.0, 0.0};
  out.status.wheel_force_n = 0.0;
}

void BalanceController::step(const ControlInput& in, ControlOutput& out) noexcept {
  ControlStatus& st = out.status;
  st = ControlStatus{};
  const StateEstimate& est = estimator_.update(in.motors, in.imu, in.now_mono_ns);
  st.estimate = est;
  const double dt = in.dt_s > 0.0 && std::isfinite(in.dt_s) ? in.dt_s : cfg_.loop_period_s;
  // Height reference: slewed toward the commanded height within the schedule's range.
  const double h_cmd =
      std::isnan(in.command.height_m)
          ? cfg_.height.height_des_m
          : std::clamp(in.command.height_m, cfg_.height.min_height_m, cfg_.height.height_des_m);
  const double h_step = cfg_.height.max_rate_mps * dt;
  height_ref_m_ += std::clamp(h_cmd - height_ref_m_, -h_step, h_step);
  st.height_des_m = height_ref_m_;
  st.height_settled = height_ref_m_ == h_cmd && std::abs(est.height_m - h_cmd) < 0.01 &&
                      std::abs(est.height_rate_mps) < 0.02;
  if (!est.valid) {
    disturbance_.reset();
    reference_.reset(est.x_m, est.yaw_rad);
    st.reference = reference_.reference();
    damping_command(out);
    return;
  }
  if (std::abs(est.pitch_rad) > cfg_.fall.pitch_limit_rad) fallen_ = true;
  st.fallen = fallen_;
  {
    DisturbanceInput di;
    di.valid = !fallen_;
    di.pitch_rad = est.pitch_rad;
    di.pitch_rate_radps = est.pitch_rate_radps;
    di.xd_mps = est.xd_mps;
    di.height_m = est.height_m;
    di.wheel_torque_sum_nm = in.motors.motors[index(Motor::kWheelLeft)].torque_nm +
                             in.motors.motors[index(Motor::kWheelRight)].torque_nm;
    di.rate_sample_count = in.imu.sample_count;
    st.disturbance = disturbance_.update(di, dt);
  }
  const Reference& ref = reference_.update(in.command, est.x_m, est.yaw_rad, dt);
  st.reference = ref;
  if (fallen_) {
    damping_command(out);
    return;
  }

  // Balance: u = u_ff - K (q - q_ref).
  const Eigen::Vector4d err(est.x_m - ref.x_m, est.pitch_rad - ref.tilt_rad,
                            est.xd_mps - ref.xd_mps, est.pitch_rate_radps - ref.tilt_rate_radps);
  // Gain and feedforward model at the measured height (the gain schedule's range).
  const double h = std::clamp(est.height_m, cfg_.height.min_height_m, cfg_.height.height_des_m);
  const WipParams wip = wip_params(cfg_.model, h);
  const double u_ff = wip.m_x() * ref.xdd_mps2 + wip.m_l() * ref.tilt_accel_radps2;
  const double u = u_ff - schedule_.at(h).dot(err);
  const double r = cfg_.model.wheel_radius_m;
  const double limit = cfg_.limits.wheel_torque_nm;
  double half = 0.5 * u * r;
  if (std::abs(half) > limit) {
    half = std::copysign(limit, half);
    st.wheel_torque_saturated = true;
  }
  // Yaw takes what the balance part leaves.
  const double tau_yaw_req = yaw_pd_torque_nm(cfg_.yaw, ref.yaw_rad - est.yaw_rad,
                                              ref.yaw_rate_radps - est.yaw_rate_radps);
  const double yaw_room = std::max(0.0, limit - std::abs(half));
  const double tau_yaw = std::clamp(tau_yaw_req, -yaw_room, yaw_room);
  st.yaw_torque_limited = tau_yaw != tau_yaw_req;

  const double speed_l = in.motors.motors[index(Motor::kWheelLeft)].velocity_radps;
  const double speed_r = in.motors.motors[index(Motor::kWheelRight)].velocity_radps;
  const double tau_l =
      limit_torque(half - tau_yaw, limit, speed_l, st.wheel_torque_saturated, st.speed_limited);
  const double tau_r =
      limit_torque(half + tau_yaw, limit, speed_r, st.wheel_torque_saturated, st.speed_limited);

  const double hip_angle_des_rad = hip_angle_for_height_rad(cfg_.model, height_ref_m_);
  std::array<double, 2> hip{};
  for (std::size_t leg = 0; leg < 2; ++leg) {
    const double tau = height_pd_torque_nm(cfg_.model, cfg_.height, est.hip_angle_rad[leg],
                                           est.hip_rate_radps[leg], hip_angle_des_rad);
    const double speed =
        in.motors.motors[leg == 0 ? index(Motor::kHipLeft) : index(Motor::kHipRight)]
            .velocity_radps;
    hip[leg] = limit_torque(tau, cfg_.limits.hip_torque_nm, speed, st.hip_torque_saturated,
                            st.speed_limited);
  }

  for (auto& m : out.command.motors) m = MotorCommand{};
  out.command.motors[index(Motor::kWheelLeft)].torque_ff_nm = tau_l;
  out.command.motors[index(Motor::kWheelRight)].torque_ff_nm = tau_r;
  out.command.motors[index(Motor::kHipLeft)].torque_ff_nm = hip[0];
  out.command.motors[index(Motor::kHipRight)].torque_ff_nm = hip[1];
  st.wheel_torque_nm = {tau_l, tau_r};
  st.hip_torque_nm = hip;
  st.wheel_force_n = (tau_l + tau_r) / r;
}

}  // namespace satyrr::robot::control
