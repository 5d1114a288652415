#pragma once
// The simulated pilot's balance reflex (issue 19): it leans against a force on its torso that
// its own lean does not explain, the way a person pushed from behind leans back.
//
// Model (one axis, the torso point's p_x; constants below, assumed, not measured):
//   expected  = -K_s p - D_s p'                  the spring the pilot knows it leans on
//                                                 (its profile's stiffness and damping)
//   unexpected = f_dev - expected                 f_dev: the device's generalised force on p_x
//   d' = (unexpected - d) / T_r                   reflex latency as a first-order lag
//   lean = clamp(-k_r d, -lean_max, lean_max)     added to the pilot's lean target
// With the force feedback on, `unexpected` is the rendered feedback (the spring part cancels
// while the actuators are unsaturated): a forward push on the robot pushes the torso forward,
// the pilot leans back, the velocity mapping commands the robot backward, against the push.
// Pure: no allocation, the time given as dt.
#include <algorithm>

namespace satyrr::hmi_sim {

struct BalanceReflexParams {
  bool enabled = false;
  double gain_m_per_n = 0.003;  // k_r: 10 N unexpected -> 3 cm lean against it
  double latency_s = 0.12;      // T_r: human postural reflexes answer in ~100-150 ms
  double max_lean_m = 0.06;     // lean_max
};

class BalanceReflex {
 public:
  BalanceReflex(const BalanceReflexParams& p, double spring_stiffness_n_per_m,
                double spring_damping_n_s_per_m)
      : p_(p), k_(spring_stiffness_n_per_m), d_(spring_damping_n_s_per_m) {}

  // One step: the device's force on p_x and the torso state; returns the lean offset (m).
  double step(double device_force_n, double p_x_m, double p_x_rate_mps, double dt_s) noexcept {
    if (!p_.enabled || !(dt_s > 0.0)) return lean_m_ = 0.0;
    const double unexpected = device_force_n + k_ * p_x_m + d_ * p_x_rate_mps;
    filtered_n_ += (unexpected - filtered_n_) * (dt_s / (p_.latency_s + dt_s));
    lean_m_ = std::clamp(-p_.gain_m_per_n * filtered_n_, -p_.max_lean_m, p_.max_lean_m);
    return lean_m_;
  }
  double lean_m() const noexcept { return lean_m_; }
  double felt_unexpected_n() const noexcept { return filtered_n_; }

 private:
  BalanceReflexParams p_;
  double k_, d_;
  double filtered_n_ = 0.0;
  double lean_m_ = 0.0;
};

}  // namespace satyrr::hmi_sim
