#pragma once
// A pilot profile (deploy/config/pilots/*.yaml): which mapping, its gains, the operator's
// comfortable maximum lean (from the calibration step) and the virtual spring.
//
// Conventions: p_x (m) is the torso point's forward displacement from the rest point,
// positive forward; gamma_h (rad) the twist about +z (up), positive to the left (CCW seen
// from above); theta_H = atan2(p_x, pivot_height_m) the human tilt, forward positive.
// Sensitivity S = xdot_max / theta_H_max (paper Sec. VI-C), in (m/s)/rad.
// Parsed from YAML by satyrr::hmi_core_config (satyrr/hmi/hmi_config_yaml.hpp).
#include <cstdint>
#include <string>

#include "satyrr/common/config_fields.hpp"
#include "satyrr/common/range.hpp"
#include "satyrr/hmi/piecewise_mapping.hpp"

namespace satyrr::hmi {

enum class MappingMode { kVelocity, kAcceleration };
// Values equal TeleopCommand.msg's INPUT_SOURCE_* (0 there is the scripted input, no pilot);
// static_asserts at the HMI's DDS edge.
enum class InputSource : std::uint8_t { kTorso = 1, kForcePlate = 2, kJoystick = 3 };

struct SpringParams {
  double stiffness_px_npm = 400.0;       // along p_x
  double stiffness_gamma_nmprad = 40.0;  // about z
  double damping_px_nspm = 60.0;
  double damping_gamma_nmsprad = 4.0;
  double rest_px_m = 0.0;
  double rest_gamma_rad = 0.0;
  double velocity_filter_cutoff_hz = 30.0;  // low-pass on the differentiated torso pose
};

struct PilotProfile {
  std::string name = "unnamed";
  MappingMode mapping = MappingMode::kVelocity;
  InputSource source = InputSource::kTorso;
  double theta_h_max_rad = 0.15;  // comfortable maximum lean (calibration)
  double pivot_height_m = 1.0;    // torso point above the ankle
  TwoSlopeMap velocity;           // p_x (m) -> xdot_des (m/s)
  TwoSlopeMap yaw;                // gamma_h (rad) -> yaw rate (rad/s)
  TiltMap tilt;                   // theta_H (rad) -> theta_R^des (rad)
  double tilt_derivative_cutoff_hz = 5.0;
  SpringParams spring;

  double sensitivity_mps_per_rad() const { return velocity.output_max / theta_h_max_rad; }

  // Calibration, the three maps (velocity capped at the robot's 1.4 m/s) and the spring;
  // throws std::invalid_argument naming the field ("pilot.spring.rest_px_m") and the value.
  void validate() const;
};

// The field tables of a pilot profile (satyrr/common/config_fields.hpp): each key once; the
// member initialisers are the defaults. The three maps (velocity_mapping, yaw_mapping,
// acceleration_mapping) are read by parse_two_slope_map / parse_tilt_map: their keys name the
// map's input (p_db_m, gamma_db_rad) and one of two keys is derived from the other.
template <class V, fields::Of<SpringParams> C>
void visit_fields(V& v, C& c) {
  v.number("stiffness_px_npm", c.stiffness_px_npm, Range::non_negative(), "along p_x");
  v.number("stiffness_gamma_nmprad", c.stiffness_gamma_nmprad, Range::non_negative(), "about z");
  v.number("damping_px_nspm", c.damping_px_nspm, Range::non_negative(), "along p_x");
  v.number("damping_gamma_nmsprad", c.damping_gamma_nmsprad, Range::non_negative(), "about z");
  v.number("rest_px_m", c.rest_px_m, Range::closed(-0.2, 0.2), "the spring's rest point in p_x");
  v.number("rest_gamma_rad", c.rest_gamma_rad, Range::closed(-0.5, 0.5), "the spring's rest twist");
  v.number("velocity_filter_cutoff_hz", c.velocity_filter_cutoff_hz, Range{0.0, 200.0, false, true},
           "low-pass on the differentiated torso pose");
}

inline constexpr fields::Named<MappingMode> kMappingModeNames[] = {
    {"velocity", MappingMode::kVelocity}, {"acceleration", MappingMode::kAcceleration}};
inline constexpr fields::Named<InputSource> kInputSourceNames[] = {
    {"torso", InputSource::kTorso},
    {"force_plate", InputSource::kForcePlate},
    {"joystick", InputSource::kJoystick}};

template <class V, fields::Of<PilotProfile> C>
void visit_fields(V& v, C& c) {
  v.string("pilot", c.name, "the pilot's name");
  v.choice("mapping", c.mapping, kMappingModeNames,
           "velocity: lean -> wheel velocity; acceleration: lean -> robot tilt");
  v.choice("input_source", c.source, kInputSourceNames, "what the pilot drives with");
  v.group("calibration", "the lean calibration's result (lean_calibration.hpp)", [&c](auto& g) {
    g.required("theta_h_max_rad", c.theta_h_max_rad, Range{0.0, 0.6, false, true},
               "comfortable maximum lean");
    g.number("pivot_height_m", c.pivot_height_m, Range::closed(0.5, 2.0),
             "torso point above the ankle");
  });
  v.section("spring", c.spring, "the virtual spring on the torso");
}

}  // namespace satyrr::hmi
