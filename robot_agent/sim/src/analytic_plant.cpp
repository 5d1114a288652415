#include "satyrr/robot/sim/analytic_plant.hpp"

#include <algorithm>
#include <cmath>

namespace satyrr::robot::sim {

namespace {
constexpr std::size_t kHipL = index(Motor::kHipLeft);
constexpr std::size_t kHipR = index(Motor::kHipRight);
constexpr std::size_t kWheelL = index(Motor::kWheelLeft);
constexpr std::size_t kWheelR = index(Motor::kWheelRight);
constexpr double kHipMinRad = kHipStopMinRad;
constexpr double kHipMaxRad = kHipStopMaxRad;
constexpr double kStopStiffness = 500.0;  // N m / rad
constexpr double kStopDamping = 5.0;      // N m s / rad
}  // namespace

AnalyticPlant::AnalyticPlant(const SimConfig& config) : Plant(config) {
  const control::RobotModel& m = model();
  const double half_track = 0.5 * m.wheel_separation_m;
  const double r = m.wheel_radius_m;
  yaw_inertia_kgm2_ =
      m.body_yaw_inertia_kgm2 +
      2.0 * (m.wheel_mass_kg + m.wheel_inertia_kgm2 / (r * r)) * half_track * half_track;
  PlantState initial;
  initial.pitch_rad = config.initial_pitch_rad;
  const double th1 = control::hip_angle_for_height_rad(m, m.nominal_height_m);
  initial.hip_angle_rad = {th1, th1};
  reset(initial);
}

void AnalyticPlant::reset(const PlantState& p) {
  s_ << p.x_m, p.pitch_rad, p.xd_mps, p.pitch_rate_radps, p.yaw_rad, p.yaw_rate_radps,
      p.hip_angle_rad[0], p.hip_rate_radps[0], p.hip_angle_rad[1], p.hip_rate_radps[1], p.pos_x_m,
      p.pos_y_m;
  reset_common();
}

JointStates AnalyticPlant::joints_of(const Vec& s) const noexcept {
  const double r = model().wheel_radius_m;
  const double half_track = 0.5 * model().wheel_separation_m;
  JointStates j{};
  j[kHipL].position_rad = s(6);
  j[kHipL].velocity_radps = s(7);
  j[kHipR].position_rad = s(8);
  j[kHipR].velocity_radps = s(9);
  j[kWheelL].position_rad = (s(0) - half_track * s(4)) / r - s(1);
  j[kWheelL].velocity_radps = (s(2) - half_track * s(5)) / r - s(3);
  j[kWheelR].position_rad = (s(0) + half_track * s(4)) / r - s(1);
  j[kWheelR].velocity_radps = (s(2) + half_track * s(5)) / r - s(3);
  for (std::size_t i = 0; i < kMotorCount; ++i) j[i].torque_nm = applied_torque_nm_[i];
  return j;
}

Eigen::Vector2d AnalyticPlant::ground_force(const Vec& s, double h_mean_m,
                                            bool& touching) const noexcept {
  const double th = s(1), thd = s(3), xd = s(2);
  const double sn = std::sin(th), cs = std::cos(th);
  const double l = model().leg_link_length_m;
  const double top = h_mean_m + config().body_top_above_hip_m;
  const double d = config().body_half_depth_m;
  // (a, c): up along the hip-wheel line, forward; from the wheel axle.
  const std::array<std::array<double, 2>, 6> points{{{h_mean_m, d},
                                                     {h_mean_m, -d},
                                                     {top, d},
                                                     {top, -d},
                                                     {l * std::cos(s(6)), l * std::sin(s(6))},
                                                     {l * std::cos(s(8)), l * std::sin(s(8))}}};
  Eigen::Vector2d q = Eigen::Vector2d::Zero();
  touching = false;
  for (const auto& [a, c] : points) {
    const double z = model().wheel_radius_m + a * cs - c * sn;
    if (z >= 0.0) continue;
    touching = true;
    const double dz_dth = -a * sn - c * cs;  // vertical lever of the pitch
    const double dx_dth = a * cs - c * sn;   // horizontal lever of the pitch
    const double normal = std::max(0.0, -config().ground_stiffness_n_per_m * z -
                                            config().ground_damping_n_s_per_m * dz_dth * thd);
    const double friction =
        -config().ground_friction * normal * std::tanh((xd + dx_dth * thd) / 0.01);
    q(0) += friction;
    q(1) += normal * dz_dth + friction * dx_dth;
  }
  return q;
}

AnalyticPlant::Vec AnalyticPlant::derivative(const Vec& s, bool record) noexcept {
  const JointStates joints = joints_of(s);
  std::array<double, kMotorCount> tau{};
  for (std::size_t i = 0; i < kMotorCount; ++i) {
    tau[i] = motor_torque_nm(i, joints[i].position_rad, joints[i].velocity_radps, record);
  }
  if (record) applied_torque_nm_ = tau;
  const double tl = tau[kWheelL] + wheel_friction_nm(joints[kWheelL].velocity_radps);
  const double tr = tau[kWheelR] + wheel_friction_nm(joints[kWheelR].velocity_radps);
  const double r = model().wheel_radius_m;

  const double h =
      0.5 * (control::leg_height_m(model(), s(6)) + control::leg_height_m(model(), s(8)));
  const control::WipParams wip = control::wip_params(model(), h);
  const control::WipState q(s(0), s(1), s(2), s(3));
  bool touching = false;
  const Eigen::Vector2d ground = ground_force(s, h, touching);
  if (record) {
    // Body CoM at L along the hip-wheel line: velocity (xd + L cos th thd, -L sin th thd).
    const double len = wip.pendulum_length_m;
    const double speed =
        touching && !ground_contact()
            ? std::hypot(s(2) + len * std::cos(s(1)) * s(3), len * std::sin(s(1)) * s(3))
            : 0.0;
    note_ground_contact(touching, speed);
  }
  const Eigen::Vector2d acc =
      control::wip_accelerations(wip, q, (tl + tr) / r, push_force_n(), ground);

  Vec d;
  d(0) = s(2);
  d(1) = s(3);
  d(2) = acc(0);
  d(3) = acc(1);
  d(4) = s(5);
  d(5) = 0.5 * model().wheel_separation_m / r * (tr - tl) / yaw_inertia_kgm2_;
  const double m_leg = 0.5 * model().body_mass_kg;
  for (int leg = 0; leg < 2; ++leg) {
    const double th1 = s(6 + 2 * leg);
    const double th1d = s(7 + 2 * leg);
    const double jc = control::leg_jacobian_m_per_rad(model(), th1);
    const double jc_dot = -2.0 * model().leg_link_length_m * std::cos(th1);
    double t_hip =
        tau[leg == 0 ? kHipL : kHipR] - config().hip_viscous_friction_nm_s_per_rad * th1d;
    // Hard stops of the leg (stiff spring-damper): fully extended and fully folded.
    if (th1 < kHipMinRad) t_hip += kStopStiffness * (kHipMinRad - th1) - kStopDamping * th1d;
    if (th1 > kHipMaxRad) t_hip += kStopStiffness * (kHipMaxRad - th1) - kStopDamping * th1d;
    d(6 + 2 * leg) = th1d;
    d(7 + 2 * leg) = (t_hip - m_leg * (jc * jc_dot * th1d * th1d + model().gravity_mps2 * jc)) /
                     (model().leg_inertia_kgm2 + m_leg * jc * jc);
  }
  d(10) = s(2) * std::cos(s(4));
  d(11) = s(2) * std::sin(s(4));
  return d;
}

void AnalyticPlant::advance(std::int64_t dt_ns) noexcept {
  if (dt_ns <= 0) return;
  const double dt_s = static_cast<double>(dt_ns) * 1e-9;
  const auto n = static_cast<std::int64_t>(std::ceil(dt_s * config().integration_rate_hz - 1e-9));
  const std::int64_t t_end = time_ns() + dt_ns;
  for (std::int64_t i = 0; i < n; ++i) {
    apply_due_commands();
    const std::int64_t t_next = time_ns() + (t_end - time_ns()) / (n - i);
    const double h = static_cast<double>(t_next - time_ns()) * 1e-9;
    const Vec k1 = derivative(s_, true);
    const Vec k2 = derivative(s_ + 0.5 * h * k1, false);
    const Vec k3 = derivative(s_ + 0.5 * h * k2, false);
    const Vec k4 = derivative(s_ + h * k3, false);
    s_ += h / 6.0 * (k1 + 2.0 * k2 + 2.0 * k3 + k4);
    advance_time_to(t_next);
  }
  apply_due_commands();
}

PlantState AnalyticPlant::state() const noexcept {
  PlantState p;
  p.x_m = s_(0);
  p.pitch_rad = s_(1);
  p.xd_mps = s_(2);
  p.pitch_rate_radps = s_(3);
  p.yaw_rad = s_(4);
  p.yaw_rate_radps = s_(5);
  p.hip_angle_rad = {s_(6), s_(8)};
  p.hip_rate_radps = {s_(7), s_(9)};
  p.pos_x_m = s_(10);
  p.pos_y_m = s_(11);
  p.height_m =
      0.5 * (control::leg_height_m(model(), s_(6)) + control::leg_height_m(model(), s_(8)));
  return p;
}

JointStates AnalyticPlant::joint_states() const noexcept { return joints_of(s_); }

}  // namespace satyrr::robot::sim
