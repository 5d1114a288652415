#include "satyrr/hmi/hmi_config_yaml.hpp"

namespace satyrr::hmi {

using config::Range;

PilotProfile parse_pilot_profile(config::ConfigSection s) {
  PilotProfile p;
  p.name = s.string("pilot", "unnamed");
  p.mapping = s.choice("mapping", "velocity", {"velocity", "acceleration"}) == "velocity"
                  ? MappingMode::kVelocity
                  : MappingMode::kAcceleration;
  const auto src = s.choice("input_source", "torso", {"torso", "force_plate", "joystick"});
  p.source = src == "torso"         ? InputSource::kTorso
             : src == "force_plate" ? InputSource::kForcePlate
                                    : InputSource::kJoystick;

  auto cal = s.section("calibration");
  p.theta_h_max_rad = cal.required_number("theta_h_max_rad", Range{0.0, 0.6, false, true});
  p.pivot_height_m = cal.number("pivot_height_m", 1.0, Range::closed(0.5, 2.0));
  cal.finish();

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

  auto sp = s.section("spring");
  p.spring.stiffness_px_npm = sp.number("stiffness_px_npm", 400.0, Range::non_negative());
  p.spring.stiffness_gamma_nmprad =
      sp.number("stiffness_gamma_nmprad", 40.0, Range::non_negative());
  p.spring.damping_px_nspm = sp.number("damping_px_nspm", 60.0, Range::non_negative());
  p.spring.damping_gamma_nmsprad = sp.number("damping_gamma_nmsprad", 4.0, Range::non_negative());
  p.spring.rest_px_m = sp.number("rest_px_m", 0.0, Range::closed(-0.2, 0.2));
  p.spring.rest_gamma_rad = sp.number("rest_gamma_rad", 0.0, Range::closed(-0.5, 0.5));
  p.spring.velocity_filter_cutoff_hz =
      sp.number("velocity_filter_cutoff_hz", 30.0, Range{0.0, 200.0, false, true});
  sp.finish();
  s.finish();
  return config::validated(s, p);
}

PilotProfile load_pilot_profile(const std::string& path) {
  return parse_pilot_profile(config::ConfigSection::load_file(path));
}

}  // namespace satyrr::hmi
