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
#include "satyrr/common/config_reader.hpp"

namespace satyrr::hmi {

struct TwoSlopeMap {
  double dead_band = 0.0;   // u_db
  double slope_1 = 0.0;     // a1
  double switch_point = 0.0;  // u_swp
  double slope_2 = 0.0;     // a2
  double input_max = 0.0;   // u_max
  double output_max = 0.0;  // y_max
  double c_swp = 0.0;       // derived: a1 * (u_swp - u_db)

  double operator()(double u) const noexcept;
};

struct TiltMap {
  double dead_band = 0.0;
  double slope = 0.0;
  double input_max = 0.0;
  double output_max = 0.0;

  double operator()(double u) const noexcept;
};

// Key names of one two-slope section, so velocity and yaw sections read naturally in YAML.
struct TwoSlopeKeys {
  const char* dead_band;
  const char* switch_point;
  const char* input_max;
  const char* output_max;
};

// Parses a two-slope section (keys from `keys`, plus alpha_1 and alpha_2), derives c_swp and
// whichever of alpha_2 / input_max is absent, and refuses contradictions with file:line: key.
TwoSlopeMap parse_two_slope_map(config::ConfigSection s, const TwoSlopeKeys& keys);

// Parses an acceleration-mapping section: theta_db_rad, alpha, theta_h_max_rad,
// theta_r_max_rad (one of alpha / theta_r_max_rad may be omitted and is derived).
// `theta_h_max_default_rad` (> 0) is used when theta_h_max_rad is absent (the calibration).
TiltMap parse_tilt_map(config::ConfigSection& s, double theta_h_max_default_rad);

}  // namespace satyrr::hmi
