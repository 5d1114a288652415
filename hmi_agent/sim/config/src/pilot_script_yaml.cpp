#include "satyrr/hmi_sim/pilot_script_yaml.hpp"

#include <cmath>

namespace satyrr::hmi_sim {

PilotScript parse_pilot_script(config::ConfigSection s, double pivot_height_m) {
  using config::Range;
  std::vector<PilotKeyframe> frames;
  for (auto& k : s.sections("keyframes")) {
    PilotKeyframe f;
    f.t_s = k.required_number("t_s", Range::non_negative());
    if (!frames.empty() && f.t_s < frames.back().t_s)
      k.fail("t_s", "keyframes must be in time order");
    if (k.has("p_x_m") && k.has("theta_h_rad"))
      k.fail("theta_h_rad", "give p_x_m or theta_h_rad, not both");
    if (k.has("theta_h_rad"))
      f.target.p_x_m =
          pivot_height_m * std::tan(k.required_number("theta_h_rad", Range::closed(-0.6, 0.6)));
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
