#pragma once
// Generalised-momentum disturbance observer on the WIP (issue 19): the external horizontal
// force on the body, estimated at the loop rate from what the balance step already has
// (the estimate's pitch, pitch rate, wheel velocity and height; the motors' wheel torques).
//
// Model (wip_model.hpp, same sign convention), q = [x_w, th], M(q) qdd + h(q, qd) = B u + tau_ext:
//   M = [[m_x, m_o L cos th], [m_o L cos th, J]],   J = m_o L^2 + I_o
//   h = [-m_o L sin th thd^2, -m_o g L sin th],     B u = [u, -c r u],  u = (tau_L + tau_R) / r
//   tau_ext = [F, F L cos th] for a horizontal force F at the body CoM (height L above the axle)
//           + [d/r, -c d]      for an unmodelled wheel torque d (friction, torque error).
// Generalised momentum p = M qd; its rate is exact in the state (Mdot qd - h + B u + tau_ext):
//   pdot = [u, m_o g L sin th - m_o L sin th thd xd - c r u] + tau_ext =: beta + tau_ext.
// Observer (De Luca's residual), discrete with the loop's dt, started at the first valid step:
//   s_k = s_{k-1} + dt (beta_k + r_{k-1}),  s_0 = p_0;   r_k = K_o (p_k - s_k),  K_o = 2 pi f_o
// so r follows tau_ext through a first-order low pass of bandwidth f_o (`bandwidth_hz`): the
// model's own inertial forces (a commanded acceleration) are in p and beta, not in r.
// Multi-rate: the pitch rate comes from the IMU (VN-100: 200 Hz, held between samples), and a
// held rate makes p lag by up to one IMU period (the measured p jumps at each sample, and
// K_o passes such a jump straight into r: +-6 N spikes at the 1 m/s start measured with the
// frame-level simulation). So s integrates at every step, but r (which needs p) is updated
// only on the step that brought a new IMU sample (`rate_sample_count` changed) and held
// between; then F passes a first-order output low pass (`output_filter_hz`, 0: none) that
// takes out the IMU rate noise (sigma 0.005 rad/s: ~0.8 N per sample through K_o alone).
// Separation: r = [F + d/r, F L cos th - c d] gives
//   F = (c r r_x + r_th) / (c r + L cos th),   d = r (r_x - F)
// The force estimate is the combination that does not see the wheel torque at all (the row
// [c r, 1] annihilates B), so torque-constant errors, gearbox and axle friction go to d, not
// to F. update() does not allocate, lock, log or throw.
#include <cstdint>
#include <string_view>

#include "satyrr/common/config_fields.hpp"
#include "satyrr/common/range.hpp"
#include "satyrr/robot/control/robot_model.hpp"

namespace satyrr::robot::control {

struct DisturbanceObserverConfig {
  bool enabled = true;
  double bandwidth_hz = 10.0;      // f_o: 63 % of a step in 1 / (2 pi f_o) = 16 ms, 90 % in 37 ms
  double output_filter_hz = 20.0;  // low pass on F (0: none); 10 + 20 Hz: 90 % of a step in 50 ms
  double max_force_n =
      200.0;  // |F| is clamped here (a fall, a collision: no wild values downstream)

  // Throws std::invalid_argument naming the field ("control.disturbance.bandwidth_hz"); the
  // bandwidth must keep K_o dt <= 0.5 at `loop_period_s`.
  void validate(double loop_period_s) const;
};

template <class V, fields::Of<DisturbanceObserverConfig> C>
void visit_fields(V& v, C& c) {
  v.boolean("enabled", c.enabled, "estimate the external force (ForceFeedback)");
  v.number("bandwidth_hz", c.bandwidth_hz, Range::closed(0.5, 100.0),
           "momentum observer's low pass: 90 % of a step in 37 ms (issue 19: 100 ms)");
  v.number("output_filter_hz", c.output_filter_hz, Range::closed(0.0, 200.0),
           "low pass on the estimate against the IMU rate noise (0: none)");
  v.number("max_force_n", c.max_force_n, Range::positive(),
           "|F| clamped here (a fall, a collision: no wild values downstream)");
}

// The discrete observer's margin at `loop_period_s`: 2 pi bandwidth_hz x period <= 0.5;
// `field` names bandwidth_hz for the caller's path.
void check_bandwidth_rule(const DisturbanceObserverConfig& c, double loop_period_s,
                          std::string_view field, const fields::RuleCheck& r);

// One step's inputs, plain (the balance step's estimate and motor readings).
struct DisturbanceInput {
  bool valid = false;  // estimate valid and upright (not fallen): else the observer restarts
  double pitch_rad = 0.0;
  double pitch_rate_radps = 0.0;
  double xd_mps = 0.0;               // wheel axle velocity
  double height_m = 0.0;             // hip-to-wheel distance (L = h + com_above_hip)
  double wheel_torque_sum_nm = 0.0;  // tau_L + tau_R as the motors report them
  std::uint64_t rate_sample_count =
      0;  // the IMU's sample counter: a change = a new pitch-rate sample
};

struct DisturbanceEstimate {
  bool valid = false;         // the observer ran this step (it restarts after an invalid step)
  double body_force_n = 0.0;  // F: horizontal, +x forward, at the body CoM (clamped)
  double wheel_torque_residual_nm = 0.0;  // d: unmodelled wheel torque (friction, torque error)
  double residual_x_n = 0.0;              // r_x
  double residual_pitch_nm = 0.0;         // r_th
  double com_height_above_axle_m = 0.0;   // L, where F acts
};

class DisturbanceObserver {
 public:
  // Throws std::invalid_argument when config.validate(loop_period_s) or model.validate() does.
  DisturbanceObserver(const RobotModel& model, const DisturbanceObserverConfig& config,
                      double loop_period_s);
  void reset() noexcept;  // next valid update starts from zero
  const DisturbanceEstimate& update(const DisturbanceInput& in, double dt_s) noexcept;
  const DisturbanceEstimate& estimate() const noexcept { return est_; }
  const DisturbanceObserverConfig& config() const noexcept { return cfg_; }

 private:
  RobotModel model_;
  DisturbanceObserverConfig cfg_;
  double gain_per_s_ = 0.0;
  bool started_ = false;
  double s_x_ = 0.0, s_th_ = 0.0;  // integral state
  double r_x_ = 0.0, r_th_ = 0.0;  // residual of the last step
  double force_filtered_n_ = 0.0;
  std::uint64_t last_rate_sample_ = 0;
  DisturbanceEstimate est_{};
};

}  // namespace satyrr::robot::control
