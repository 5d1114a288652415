#include "satyrr/common/config_table_reader.hpp"
#include "satyrr/hmi/hmi_config_yaml.hpp"

namespace satyrr::hmi {

using config::Range;

PilotProfile parse_pilot_profile(config::ConfigSection s) {
  PilotProfile p;
  // The table's keys first: the tilt map's theta_h_max_rad defaults to the calibration's.
  config::read_fields(s, p);

  p.velocity = parse_two_slope_map(s.section("velocity_mapping"),
                                   {"p_db_m", "p_swp_m", "p_max_m", "xdot_max_mps"});
  if (p.velocity.output_max > 1.4)
    s.section("velocity_mapping").fail("xdot_max_mps", "exceeds the robot's top speed, 1.4 m/s");
  p.yaw = parse_two_slope_map(s.section("yaw_mapping"), {"gamma_db_rad", "gamma_swp_rad",
                                                         "gamma_max_rad", "yaw_rate_max_radps"});

  auto acc = s.section("acceleration_mapping");
  p.tilt = parse_tilt_map(acc, p.theta_h_max_rad);
  // w*dt <= 0.5 at 1 kHz keeps the semi-implicit integration of the filter well damped.
  p.tilt_derivative_cutoff_hz =
      acc.number("derivative_cutoff_hz", 5.0, Range{0.0, 80.0, false, true});
  acc.finish();
  s.finish();
  return config::validated(s, p);
}

PilotProfile load_pilot_profile(const std::string& path) {
  return parse_pilot_profile(config::ConfigSection::load_file(path));
}

}  // namespace satyrr::hmi
