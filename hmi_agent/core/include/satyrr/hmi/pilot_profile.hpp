#pragma once
// A pilot profile (deploy/config/pilots/*.yaml): which mapping, its gains, the operator's
// comfortable maximum lean (from the calibration step) and the virtual spring.
//
// Conventions: p_x (m) is the torso point's forward displacement from the rest point,
// positive forward; gamma_h (rad) the twist about +z (up), positive to the left (CCW seen
// from above); theta_H = atan2(p_x, pivot_height_m) the human tilt, forward positive.
// Sensitivity S = xdot_max / theta_H_max (paper Sec. VI-C), in (m/s)/rad.
#include <cstdint>
// Parsed from YAML by satyrr::hmi_core_config (satyrr/hmi/hmi_config_yaml.hpp).
#include <string>

#include "satyrr/hmi/piecewise_mapping.hpp"

namespace satyrr::hmi {

enum class MappingMode { kVelocity, kAcceleration };
// Values equal idl/TeleopCommand.idl's InputSource (0 there is the scripted input, no pilot);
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
  std::string name;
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

}  // namespace satyrr::hmi
