#include "satyrr/hmi/hmi_config_yaml.hpp"

namespace satyrr::hmi {

TwoSlopeMap parse_two_slope_map(config::ConfigSection s, const TwoSlopeKeys& keys) {
  using config::Range;
  TwoSlopeMap m;
  m.dead_band = s.required_number(keys.dead_band, Range::non_negative());
  m.slope_1 = s.required_number("alpha_1", Range::positive());
  m.switch_point = s.required_number(keys.switch_point, Range::positive());
  m.output_max = s.required_number(keys.output_max, Range::positive());
  if (m.switch_point <= m.dead_band)
    s.fail(keys.switch_point, "must be greater than " + std::string(keys.dead_band) + " (" +
                                  map_value_text(m.dead_band) + ")");
  m.c_swp = m.slope_1 * (m.switch_point - m.dead_band);
  if (m.c_swp >= m.output_max)
    s.fail(keys.output_max, "alpha_1 * (" + std::string(keys.switch_point) + " - " +
                                keys.dead_band + ") = " + map_value_text(m.c_swp) +
                                " already reaches " + keys.output_max +
                                ": the second section would never be used");
  const bool has_a2 = s.has("alpha_2");
  const bool has_max = s.has(keys.input_max);
  if (!has_a2 && !has_max)
    s.fail("alpha_2", std::string("give alpha_2 or ") + keys.input_max + " (the other is derived)");
  const double remaining = m.output_max - m.c_swp;
  if (has_a2) {
    m.slope_2 = s.required_number("alpha_2", Range::positive());
    const double derived_max = m.switch_point + remaining / m.slope_2;
    if (has_max) {
      m.input_max = s.required_number(keys.input_max, Range::positive());
      if (!map_values_agree(m.input_max, derived_max))
        s.fail(keys.input_max, "contradicts alpha_2: continuity at the saturation point needs " +
                                   std::string(keys.input_max) + " = " +
                                   map_value_text(derived_max) +
                                   " (alpha_2 * (max - swp) + c_swp = " + keys.output_max + ")");
    }
    m.input_max = derived_max;
  } else {
    m.input_max = s.required_number(keys.input_max, Range::positive());
    if (m.input_max <= m.switch_point)
      s.fail(keys.input_max, "must be greater than " + std::string(keys.switch_point));
    m.slope_2 = remaining / (m.input_max - m.switch_point);
  }
  s.finish();
  return m;
}

TiltMap parse_tilt_map(config::ConfigSection& s, double theta_h_max_default_rad) {
  using config::Range;
  TiltMap m;
  m.dead_band = s.required_number("theta_db_rad", Range::non_negative());
  m.input_max = s.number("theta_h_max_rad", theta_h_max_default_rad, Range::positive());
  if (m.input_max <= m.dead_band) s.fail("theta_h_max_rad", "must be greater than theta_db_rad");
  const bool has_a = s.has("alpha");
  const bool has_ymax = s.has("theta_r_max_rad");
  if (!has_a && !has_ymax) s.fail("alpha", "give alpha or theta_r_max_rad (the other is derived)");
  const double span = m.input_max - m.dead_band;
  if (has_a) {
    m.slope = s.required_number("alpha", Range::positive());
    const double derived = m.slope * span;
    if (has_ymax) {
      m.output_max = s.required_number("theta_r_max_rad", Range::closed(0.0, 0.5));
      if (!map_values_agree(m.output_max, derived))
        s.fail("theta_r_max_rad",
               "contradicts alpha: continuity at theta_h_max_rad needs "
               "theta_r_max_rad = alpha * (theta_h_max_rad - theta_db_rad) = " +
                   map_value_text(derived));
    }
    m.output_max = derived;
    if (m.output_max > 0.5) s.fail("alpha", "gives a robot tilt above 0.5 rad at theta_h_max_rad");
  } else {
    m.output_max = s.required_number("theta_r_max_rad", Range{0.0, 0.5, false, true});
    m.slope = m.output_max / span;
  }
  return m;
}

}  // namespace satyrr::hmi
