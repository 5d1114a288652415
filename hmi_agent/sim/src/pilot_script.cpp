#include "satyrr/hmi_sim/pilot_script.hpp"

#include <stdexcept>

namespace satyrr::hmi_sim {

PilotScript::PilotScript(std::vector<PilotKeyframe> keyframes) : frames_(std::move(keyframes)) {
  for (std::size_t i = 1; i < frames_.size(); ++i)
    if (frames_[i].t_s < frames_[i - 1].t_s)
      throw std::invalid_argument("pilot script keyframes must be sorted by time");
}

PilotTarget PilotScript::target_at(double t_s) const noexcept {
  PilotTarget t;
  for (const auto& f : frames_) {
    if (f.t_s > t_s) break;
    t = f.target;
  }
  return t;
}

PilotScript& PilotScript::then(double t_s, double p_x_m, double gamma_rad, bool on_plate) {
  if (!frames_.empty() && t_s < frames_.back().t_s)
    throw std::invalid_argument("keyframe out of order");
  frames_.push_back({t_s, {p_x_m, gamma_rad, on_plate}});
  return *this;
}

PilotScript PilotScript::lean_hold_stop(double lean_px_m, double t_start_s, double hold_s) {
  PilotScript s;
  s.then(0.0, 0.0)
      .then(t_start_s, lean_px_m)
      .then(t_start_s + hold_s, 0.0)
      .then(t_start_s + hold_s + 3.0, 0.0);
  return s;
}

}  // namespace satyrr::hmi_sim
