#include "satyrr/hmi_sim/pilot_script.hpp"

#include <cmath>
#include <stdexcept>

namespace satyrr::hmi_sim {

PilotScript::PilotScript(std::vector<PilotKeyframe> keyframes) : frames_(std::move(keyframes)) {
  for (std::size_t i = 1; i < frames_.size(); ++i)
    if (frames_[i].t_s < frames_[i - 1].t_s) throw std::invalid_argument("pilot script keyframes must be sorted by time");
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
  if (!frames_.empty() && t_s < frames_.back().t_s) throw std::invalid_argument("keyframe out of order");
  frames_.push_back({t_s, {p_x_m, gamma_rad, on_plate}});
  return *this;
}

PilotScript PilotScript::lean_hold_stop(double lean_px_m, double t_start_s, double hold_s) {
  PilotScript s;
  s.then(0.0, 0.0).then(t_start_s, lean_px_m).then(t_start_s + hold_s, 0.0).then(t_start_s + hold_s + 3.0, 0.0);
  return s;
}

PilotScript parse_pilot_script(config::ConfigSection s, double pivot_height_m) {
  using config::Range;
  std::vector<PilotKeyframe> frames;
  for (auto& k : s.sections("keyframes")) {
    PilotKeyframe f;
    f.t_s = k.required_number("t_s", Range::non_negative());
    if (!frames.empty() && f.t_s < frames.back().t_s) k.fail("t_s", "keyframes must be in time order");
    if (k.has("p_x_m") && k.has("theta_h_rad")) k.fail("theta_h_rad", "give p_x_m or theta_h_rad, not both");
    if (k.has("theta_h_rad"))
      f.target.p_x_m = pivot_height_m * std::tan(k.required_number("theta_h_rad", Range::closed(-0.6, 0.6)));
    else
      f.target.p_x_m = k.number("p_x_m", 0.0, Range::closed(-0.3, 0.3));
    f.target.gamma_rad = k.number("gamma_rad", 0.0, Range::closed(-0.8, 0.8));
    f.target.on_plate = k.boolean("on_plate", true);
    k.finish();
    frames.push_back(f);
  }
  s.finish();
  return PilotScript(std::move(frames));
}

PilotScript load_pilot_script(const std::string& path, double pivot_height_m) {
  return parse_pilot_script(config::ConfigSection::load_file(path), pivot_height_m);
}

}  // namespace satyrr::hmi_sim
