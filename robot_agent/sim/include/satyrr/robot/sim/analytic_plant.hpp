#pragma once
// AnalyticPlant, the default Plant (plant.hpp): the nonlinear WIP of eq. (1)
// (control/wip_model.hpp, same sign convention, the wheel torque reacting on the body as set in the
// plant model) plus yaw and the two legs' height, integrated with RK4 at >= integration_rate_hz.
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
#include <Eigen/Dense>

#include "satyrr/robot/control/wip_model.hpp"
#include "satyrr/robot/sim/plant.hpp"

namespace satyrr::robot::sim {

class AnalyticPlant final : public Plant {
 public:
  // Throws std::invalid_argument when config.validate() does.
  explicit AnalyticPlant(const SimConfig& config);

  void reset(const PlantState& initial) override;
  void advance(std::int64_t dt_ns) noexcept override;
  PlantState state() const noexcept override;
  JointStates joint_states() const noexcept override;
  const char* backend_name() const noexcept override { return "analytic"; }

 private:
  using Vec = Eigen::Matrix<double, 12, 1>;  // x th xd thd g gd th1L th1dL th1R th1dR X Y
  Vec derivative(const Vec& s, bool record) noexcept;
  // Generalised forces [x, th] of the ground on the body; `touching`: any point below ground.
  Eigen::Vector2d ground_force(const Vec& s, double h_mean_m, bool& touching) const noexcept;
  JointStates joints_of(const Vec& s) const noexcept;

  Vec s_ = Vec::Zero();
  double yaw_inertia_kgm2_ = 0.0;
};

}  // namespace satyrr::robot::sim
