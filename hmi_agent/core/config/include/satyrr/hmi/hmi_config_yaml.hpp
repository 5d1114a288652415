#pragma once
// The YAML side of the HMI core's configs: the devices file (deploy/config/hmi_devices.yaml:
// force_plate, torso, actuators, force_feedback) and a pilot profile
// (deploy/config/pilots/*.yaml) -> HmiConfig and its parts, with file:line: key errors; each
// parser that yields a whole config ends with the core's validate().
#include <string>

#include "satyrr/common/config_reader.hpp"
#include "satyrr/hmi/force_feedback_renderer.hpp"
#include "satyrr/hmi/force_plate.hpp"
#include "satyrr/hmi/hmi_config.hpp"
#include "satyrr/hmi/piecewise_mapping.hpp"
#include "satyrr/hmi/pilot_profile.hpp"
#include "satyrr/hmi/torso_kinematics.hpp"

namespace satyrr::hmi {

// Reads the sections force_plate, torso, actuators and force_feedback of the devices file
// (each finished); the caller finishes `devices_top` after reading its own sections
// (backends, joystick: see satyrr/hmi_io/hmi_setup.hpp).
HmiConfig parse_hmi_config(config::ConfigSection& devices_top, const PilotProfile& pilot);

// force_plate: {surface_height_m, max_condition_number, occupied_on_n, occupied_off_n,
//   home_cop_x_m, home_cop_y_m, cells: [6 x {position_m, axis, gain_n_per_v, offset_v, tare_n}]}
// Refuses a singular / ill-conditioned geometry with the file, line and key.
ForcePlateConfig parse_force_plate(config::ConfigSection s);

// torso: {rest_point_m, harness_half_width_m, actuators: [2 x {base_m, min_length_m,
// max_length_m}]}
TorsoGeometry parse_torso_geometry(config::ConfigSection s);

// force_feedback: {renderer: none | direct, gain, max_age_ms, ramp_in_s, ramp_out_s,
// max_rate_n_per_s,
//                  enabled_at_start, passivity: {mode: control | observe, tolerance_j,
//                  port_rate_hz}}
ForceFeedbackConfig parse_force_feedback(config::ConfigSection s);

// A pilot profile file, or its already loaded top level.
PilotProfile parse_pilot_profile(config::ConfigSection s);
PilotProfile load_pilot_profile(const std::string& path);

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
