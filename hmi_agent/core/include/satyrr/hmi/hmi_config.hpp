#pragma once
// Everything the HMI pipeline needs, from deploy/config/hmi_devices.yaml and a pilot profile
// (parsed by satyrr::hmi_core_config: satyrr/hmi/hmi_config_yaml.hpp).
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

  // Every part: force_plate.*, torso.*, actuators.* (max_force_n, ramps), max_sample_age_s,
  // force_feedback.*, pilot.*; throws std::invalid_argument naming the field and the value.
  // HmiPipeline validates the config it is given.
  void validate() const;
};

}  // namespace satyrr::hmi
