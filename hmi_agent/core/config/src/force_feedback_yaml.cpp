#include "satyrr/hmi/hmi_config_yaml.hpp"

namespace satyrr::hmi {

ForceFeedbackConfig parse_force_feedback(config::ConfigSection s) {
  using config::Range;
  ForceFeedbackConfig c;
  c.renderer = s.choice("renderer", "none", {"none", "direct"}) == "none" ? ForceFeedbackConfig::Renderer::kNone
                                                                          : ForceFeedbackConfig::Renderer::kDirect;
  c.gain = s.number("gain", 1.0, Range::closed(0.0, 10.0));
  c.max_age_s = s.number("max_age_ms", 50.0, Range{0.0, 1000.0, false, true}) * 1e-3;
  c.ramp_in_s = s.number("ramp_in_s", 0.3, Range::non_negative());
  c.ramp_out_s = s.number("ramp_out_s", 0.3, Range::non_negative());
  c.max_rate_n_per_s = s.number("max_rate_n_per_s", c.max_rate_n_per_s, Range::positive());
  c.enabled_at_start = s.boolean("enabled_at_start", c.enabled_at_start);
  auto p = s.section("passivity");
  c.passivity_control = p.choice("mode", "control", {"control", "observe"}) == "control";
  c.passivity_tolerance_j = p.number("tolerance_j", c.passivity_tolerance_j, Range::non_negative());
  c.port_rate_hz = p.number("port_rate_hz", c.port_rate_hz, Range::closed(10.0, 1000.0));
  p.finish();
  s.finish();
  return config::validated(s, c);
}

}  // namespace satyrr::hmi
