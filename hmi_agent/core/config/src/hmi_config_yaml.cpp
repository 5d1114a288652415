#include "satyrr/hmi/hmi_config_yaml.hpp"

namespace satyrr::hmi {

HmiConfig parse_hmi_config(config::ConfigSection& top, const PilotProfile& pilot) {
  using config::Range;
  HmiConfig c;
  c.plate = parse_force_plate(top.section("force_plate"));
  c.torso = parse_torso_geometry(top.section("torso"));
  auto a = top.section("actuators");
  c.actuators.max_force_n = a.number("max_force_n", 100.0, Range{0.0, 100.0, false, true});
  c.actuators.ramp_in_s = a.number("ramp_in_s", 1.0, Range{0.0, 10.0, false, true});
  c.actuators.ramp_out_s = a.number("ramp_out_s", 0.5, Range{0.0, 10.0, false, true});
  c.max_sample_age_s = a.number("max_sample_age_ms", 20.0, Range{0.0, 1000.0, false, true}) * 1e-3;
  a.finish();
  c.force_feedback = parse_force_feedback(top.section("force_feedback"));
  c.pilot = pilot;
  return config::validated(top, c);
}

}  // namespace satyrr::hmi
