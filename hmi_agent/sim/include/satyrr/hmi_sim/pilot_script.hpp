#pragma once
// A scripted pilot: time -> target torso lean p_x (or tilt theta_H) and twist gamma_h.
// Keyframes hold their target from their time until the next keyframe (step targets; the
// pilot's human-like lag smooths them). Reusable by any test or the experiment harness:
//   PilotScript::lean_hold_stop(0.10, 1.0, 3.0)   // lean 10 cm at 1 s, hold 3 s, back upright
// YAML:  keyframes: [{t_s: 0.0, p_x_m: 0.0}, {t_s: 1.0, theta_h_rad: 0.1, gamma_rad: 0.05}]
// (theta_h_rad is converted with the pilot's pivot height: p_x = h tan(theta_H)), read by
// satyrr::hmi_sim_config (satyrr/hmi_sim/pilot_script_yaml.hpp).
#include <vector>

namespace satyrr::hmi_sim {

struct PilotTarget {
  double p_x_m = 0.0;
  double gamma_rad = 0.0;
  bool on_plate = true;  // false: the pilot steps off the plate
};

struct PilotKeyframe {
  double t_s = 0.0;
  PilotTarget target;
};

class PilotScript {
 public:
  PilotScript() = default;
  explicit PilotScript(std::vector<PilotKeyframe> keyframes);  // sorted by t_s, else throws
  PilotTarget target_at(double t_s) const noexcept;
  double duration_s() const noexcept { return frames_.empty() ? 0.0 : frames_.back().t_s; }
  const std::vector<PilotKeyframe>& keyframes() const { return frames_; }

  PilotScript& then(double t_s, double p_x_m, double gamma_rad = 0.0, bool on_plate = true);
  // Stand still, lean to lean_px_m at t_start_s, hold hold_s, back upright; ends 3 s later.
  static PilotScript lean_hold_stop(double lean_px_m, double t_start_s, double hold_s);

 private:
  std::vector<PilotKeyframe> frames_;
};

}  // namespace satyrr::hmi_sim
