#pragma once
// Everything the HMI pipeline needs, from deploy/config/hmi_devices.yaml and a pilot profile.
#include <string>

#include "satyrr/common/config_reader.hpp"
#include "satyrr/hmi/force_feedback_renderer.hpp"
#include "satyrr/hmi/force_plate.hpp"
#include "satyrr/hmi/pilot_profile.hpp"
#include "satyrr/hmi/torso_force_renderer.hpp"
#include "satyrr/hmi/torso_kinematics.hpp"

namespace satyrr::hmi {

struct HmiConfig {
  ForcePlateConfig plate;
  TorsoGeometry torso;
  ActuatorLimits actuators;
  double max_sample_age_s = 0.02;
  ForceFeedbackConfig force_feedback;
  PilotProfile pilot;
};

// Reads the sections force_plate, torso, actuators and force_feedback of the devices file
// (each finished); the caller finishes `devices_top` after reading its own sections
// (backends, joystick: see satyrr/hmi_io/hmi_setup.hpp).
HmiConfig parse_hmi_config(config::ConfigSection& devices_top, const PilotProfile& pilot);

}  // namespace satyrr::hmi
