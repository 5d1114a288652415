#pragma once
// Plant simulation of SATYRR: the nonlinear WIP of eq. (1) (control/wip_model.hpp, same
// sign convention, the wheel torque reacting on the body as set in the plant model) plus
// yaw and the two legs' height, integrated with RK4 at >= integration_rate_hz.
//
//   WIP:  eq. (1) with L = h_mean + com_above_hip (L varies quasi-statically with the legs),
//         u = (tau_wL + tau_wR) / r, tau_w = motor + axle friction, plus an external
//         horizontal push F on the body CoM (generalised forces F, F L cos th).
//   Yaw:  (I_z + 2 (m_w + I_w / r^2) (r_c / 2)^2) gdd = r_c / (2 r) (tau_wR - tau_wL)
//   Leg:  (I_leg + m J^2) th1dd + m J J' th1d^2 + m g J = tau_hip - b th1d,
//         m = m_o / 2, J = dh/dth1 = -2 l sin th1, J' = -2 l cos th1.
//   Wheels roll without slip: psi_L,R = (x -+ r_c/2 gamma) / r - th  (relative to the body,
//   zero at x = 0, gamma = 0, th = 0).
// Actuators: the Mini Cheetah impedance law tau = kp (p_des - p) + kd (v_des - v) + t_ff is
// evaluated at every RK4 stage (the firmware runs it at 40 kHz) on the command that was set
// actuation_delay_s earlier; then |tau| <= peak, and torque in the direction of motion is
// derated linearly from the knee speed to 0 at the top speed. Not modelled: wheel slip and
// lift-off, roll, the legs' effect on the pitch inertia, centripetal coupling of yaw.
// The legs have hard stops at theta_1 = 0.05 and 1.40 rad (stiff spring-damper).
// Ground contact: six points of the body, in the body frame from the wheel axle (a up along
// the hip-wheel line, c forward): the torso's four corners (a = h and h + body_top_above_hip,
// c = +-body_half_depth) and the two knees (a = l cos th1, c = l sin th1: they stick forward).
// A point at height z = r + a cos th - c sin th < 0 gets a vertical spring-damper force N
// (stiffness, damping of `sim.ground`) and Coulomb friction mu N against its horizontal
// motion, entered as generalised forces on x and th. So a fall ends lying on the knees
// (forward, ~77 deg at the nominal height) or the torso's back (~-85 deg): the pitch stays
// bounded. Contact forces act on the pitch only (not on the legs' joints), and the wheels
// keep their ground contact. The impact speed is the speed of the body's CoM at the substep a
// contact began (after a substep without any).
//
// Hook for other backends (e.g. the frame-level simulated Mini Cheetah): decode a cycle's
// frames into a MotorSetCommand, call set_motor_commands(), answer from joint_states().
#include <array>
#include <cstdint>

#include <Eigen/Dense>

#include "satyrr/robot/control/wip_model.hpp"
#include "satyrr/robot/motor_set.hpp"
#include "satyrr/robot/sim/sim_config.hpp"

namespace satyrr::robot::sim {

struct PlantState {
  double x_m = 0.0;            // wheel axle travel along the heading
  double pitch_rad = 0.0;      // forward positive
  double xd_mps = 0.0;
  double pitch_rate_radps = 0.0;
  double yaw_rad = 0.0;
  double yaw_rate_radps = 0.0;
  std::array<double, 2> hip_angle_rad{};   // [left, right] theta_1
  std::array<double, 2> hip_rate_radps{};
  double pos_x_m = 0.0;        // planar position (world frame)
  double pos_y_m = 0.0;
  double height_m = 0.0;       // mean hip-to-wheel distance (output of state(); ignored by reset())
};

// True actuator-side joint state (no quantisation): positions / velocities at the output.
struct JointState {
  double position_rad = 0.0;
  double velocity_radps = 0.0;
  double torque_nm = 0.0;      // torque the motor applied at the last substep (after limits)
};
using JointStates = std::array<JointState, kMotorCount>;

class Plant {
 public:
  // Throws std::invalid_argument when config.validate() does.
  explicit Plant(const SimConfig& config);

  // Setup: state (legs default to the nominal height). Time resets to 0.
  void reset(const PlantState& initial);
  // Impedance commands; take effect actuation_delay_s later. Noexcept, no allocation.
  void set_motor_commands(const MotorSetCommand& command) noexcept;
  // Pure torque commands (kp = kd = 0), convenience for other backends and tests.
  void set_motor_torques(const std::array<double, kMotorCount>& torque_nm) noexcept;
  // Horizontal force on the body CoM until changed (pushes in tests).
  void set_external_body_force(double force_n) noexcept { push_n_ = force_n; }
  // Integrates dt_ns forward (RK4, ceil(dt * rate) substeps).
  void advance(std::int64_t dt_ns) noexcept;

  PlantState state() const noexcept;
  JointStates joint_states() const noexcept;
  std::int64_t time_ns() const noexcept { return time_ns_; }
  double time_s() const noexcept { return static_cast<double>(time_ns_) * 1e-9; }
  // Ground contact (see above): touching now, contacts begun since reset, the body CoM's
  // speed when the last one began and the largest such speed since reset (0: none yet).
  bool ground_contact() const noexcept { return in_contact_; }
  int ground_impacts() const noexcept { return impacts_; }
  double last_impact_speed_mps() const noexcept { return last_impact_speed_mps_; }
  double peak_impact_speed_mps() const noexcept { return peak_impact_speed_mps_; }
  // Largest |torque| any motor was asked for (before the plant's own limit) since reset.
  double peak_requested_torque_nm() const noexcept { return peak_requested_nm_; }
  const control::RobotModel& model() const noexcept { return model_; }
  const SimConfig& config() const noexcept { return cfg_; }

 private:
  using Vec = Eigen::Matrix<double, 12, 1>;  // x th xd thd g gd th1L th1dL th1R th1dR X Y
  Vec derivative(const Vec& s, const MotorSetCommand& cmd, bool record) noexcept;
  // Generalised forces [x, th] of the ground on the body; `touching`: any point below ground.
  Eigen::Vector2d ground_force(const Vec& s, double h_mean_m, bool& touching) const noexcept;
  void apply_due_commands() noexcept;
  JointStates joints_of(const Vec& s) const noexcept;

  SimConfig cfg_;
  control::RobotModel model_;
  Vec s_ = Vec::Zero();
  std::int64_t time_ns_ = 0;
  double push_n_ = 0.0;
  double yaw_inertia_kgm2_ = 0.0;
  static constexpr std::size_t kQueue = 128;
  std::array<MotorSetCommand, kQueue> queue_{};
  std::array<std::int64_t, kQueue> queue_due_ns_{};
  std::size_t queue_head_ = 0;   // next write
  std::size_t queue_size_ = 0;
  MotorSetCommand applied_{};
  std::array<double, kMotorCount> applied_torque_nm_{};
  double peak_requested_nm_ = 0.0;
  bool in_contact_ = false;
  int impacts_ = 0;
  double last_impact_speed_mps_ = 0.0;
  double peak_impact_speed_mps_ = 0.0;
};

}  // namespace satyrr::robot::sim
