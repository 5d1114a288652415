#pragma once
// A standing pilot on the force plate, strapped to the two torso actuators.
//
// State q = (p_x, gamma_h) of the torso point (see TorsoKinematics). Dynamics, integrated with
// semi-implicit Euler in sub-steps:
//   m_t p''  = m_t (g / h) p + u_p + tau_dev_p      (inverted pendulum about the ankle)
//   I_z g''  = u_g + tau_dev_g                      tau_dev = J^T f  (actuator forces f)
// The human (when active) follows the scripted target r through a reaction lag
// (first-order, reaction_lag_s) and a critically damped "postural" loop of bandwidth w,
// compensates gravity, and cancels the device force it feels after force_adapt_s:
//   u_p = m_t (w^2 (r_f - p) - 2 w p') - m_t (g/h) p - F_felt,  F_felt' = (tau_dev - F_felt)/T_a
// so it reaches its target against the spring, with lag, and reacts to force changes.
// Passive mode (active = false, no toppling) leaves only the device acting: for passivity tests.
// Balance reflex (body.reflex, balance_reflex.hpp; off by default): the active pilot's lean
// target r gets the reflex's lean against unexpected device forces, updated once per advance().
// Plate: total weight m g; horizontal GRF F_x = m_t p'' - tau_dev_p; CoP
//   c_x = ankle_x + p - (h/g) (m_t/m) p'' + h_dev tau_dev_p / (m g);  free moment T_z = I_z g'' -
//   tau_dev_g.
// Raw load cells come from the plate's own calibration inverted; lengths from the geometry.
#include <Eigen/Dense>
#include <random>

#include "satyrr/hmi/hmi_config.hpp"
#include "satyrr/hmi/hmi_pipeline.hpp"
#include "satyrr/hmi_sim/balance_reflex.hpp"
#include "satyrr/hmi_sim/pilot_script.hpp"

namespace satyrr::hmi_sim {

struct PilotBodyParams {
  double mass_kg = 75.0;
  double torso_mass_kg = 45.0;  // effective mass at the torso point
  double twist_inertia_kgm2 = 1.2;
  double reaction_lag_s = 0.15;
  double lean_bandwidth_hz = 1.2;
  double twist_bandwidth_hz = 1.5;
  double force_adapt_s = 0.25;
  double ankle_x_m = 0.0;
  bool active = true;         // false: passive torso (no human, no toppling)
  double cell_noise_v = 0.0;  // white noise on raw load cells
  int substeps = 4;
  BalanceReflexParams reflex;  // leans against unexpected torso forces (balance_reflex.hpp)
};

class SimulatedPilot {
 public:
  SimulatedPilot(const satyrr::hmi::HmiConfig& config, const PilotBodyParams& body,
                 PilotScript script, unsigned seed = 1);

  void set_actuator_forces(double left_n, double right_n) noexcept { force_ << left_n, right_n; }
  // A live target (e.g. a simulated operator watching the robot) replaces the script while
  // set; clear_target_override() returns to the script.
  void set_target_override(const PilotTarget& target) noexcept {
    override_ = target;
    has_override_ = true;
  }
  void clear_target_override() noexcept { has_override_ = false; }
  void set_state(const Eigen::Vector2d& q, const Eigen::Vector2d& qdot) noexcept;
  void advance(double dt_s) noexcept;
  // Raw sensor values of the current state (stamped by the caller).
  satyrr::hmi::HmiRawSample raw_sample(std::int64_t stamp_mono_ns,
                                       std::int64_t stamp_realtime_ns) noexcept;

  double time_s() const noexcept { return t_s_; }
  const Eigen::Vector2d& q() const noexcept { return q_; }
  const Eigen::Vector2d& qdot() const noexcept { return qdot_; }
  Eigen::Vector2d device_tau() const noexcept;  // J^T f at the current pose
  const PilotScript& script() const noexcept { return script_; }
  double kinetic_energy_j() const noexcept;
  double reflex_lean_m() const noexcept { return reflex_.lean_m(); }

 private:
  satyrr::hmi::HmiConfig config_;
  PilotBodyParams body_;
  PilotScript script_;
  PilotTarget override_{};
  bool has_override_ = false;
  satyrr::hmi::ForcePlate plate_;
  satyrr::hmi::TorsoKinematics kin_;
  std::mt19937 rng_;
  double t_s_ = 0.0;
  Eigen::Vector2d q_ = Eigen::Vector2d::Zero(), qdot_ = Eigen::Vector2d::Zero(),
                  qddot_ = Eigen::Vector2d::Zero();
  Eigen::Vector2d r_f_ = Eigen::Vector2d::Zero(), felt_ = Eigen::Vector2d::Zero();
  Eigen::Vector2d force_ = Eigen::Vector2d::Zero();
  bool on_plate_ = true;
  BalanceReflex reflex_;
};

}  // namespace satyrr::hmi_sim
