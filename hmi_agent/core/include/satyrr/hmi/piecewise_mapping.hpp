#pragma once
// The paper's motion mappings (Section V), with the fixes of ARCHITECTURE.md.
//
// Two-slope map (velocity from p_x, yaw rate from gamma_h), odd in its input u:
//   y = 0                                         |u| <  u_db
//   y = sgn(u) * a1 * (|u| - u_db)                u_db <= |u| < u_swp
//   y = sgn(u) * (a2 * (|u| - u_swp) + c_swp)     u_swp <= |u| < u_max
//   y = sgn(u) * y_max                            otherwise
// with c_swp = a1 * (u_swp - u_db) (continuity at u_swp, computed, never configured) and
// a2 * (u_max - u_swp) + c_swp = y_max (continuity at u_max): the profile gives exactly
// one of a2 and u_max and the other is derived; giving both inconsistently is refused.
//
// Tilt map (acceleration mapping, human tilt theta_H -> robot tilt theta_R^des):
//   y = 0                                   |u| < u_db
//   y = sgn(u) * a * (|u| - u_db)           u_db <= |u| < u_max
//   y = sgn(u) * y_max                      otherwise
// continuous at u_max iff a * (u_max - u_db) = y_max: one of a and y_max is derived.
// The YAML side (parse_two_slope_map, parse_tilt_map) is satyrr::hmi_core_config
// (satyrr/hmi/hmi_config_yaml.hpp).
#include <string>

namespace satyrr::hmi {

struct TwoSlopeMap {
  double dead_band = 0.0;     // u_db
  double slope_1 = 0.0;       // a1
  double switch_point = 0.0;  // u_swp
  double slope_2 = 0.0;       // a2
  double input_max = 0.0;     // u_max
  double output_max = 0.0;    // y_max
  double c_swp = 0.0;         // derived: a1 * (u_swp - u_db)

  double operator()(double u) const noexcept;
  // Signs, order of the points and continuity; throws std::invalid_argument naming the field
  // as "<path>.<field>" ("pilot.velocity.slope_1") and the value.
  void validate(const std::string& path) const;
};

struct TiltMap {
  double dead_band = 0.0;
  double slope = 0.0;
  double input_max = 0.0;
  double output_max = 0.0;

  double operator()(double u) const noexcept;
  // As TwoSlopeMap::validate; output_max in (0, 0.5] rad.
  void validate(const std::string& path) const;
};

// Whether two values of a map agree within the continuity tolerance (relative 1e-6).
bool map_values_agree(double a, double b) noexcept;
// A map's number as its messages print it (9 significant digits).
std::string map_value_text(double v);

}  // namespace satyrr::hmi
