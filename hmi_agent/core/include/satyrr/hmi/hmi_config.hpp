#pragma once
// Everything the HMI pipeline needs, from deploy/config/hmi_devices.yaml and a pilot profile
// (parsed by satyrr::hmi_core_config: satyrr/hmi/hmi_config_yaml.hpp).
#include "satyrr/common/config_fields.hpp"
#include "satyrr/common/range.hpp"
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

  // Every part: force_plate.*, torso.*, actuators.* (max_force_n, ramps, max_sample_age_s),
  // force_feedback.*, pilot.*; throws std::invalid_argument naming the field and the value.
  // HmiPipeline validates the config it is given.
  void validate() const;
};

// The field table of the devices file's `actuators:` section (satyrr/common/config_fields.hpp);
// the other parts have their own tables, read by their parsers (hmi_config_yaml.hpp).
template <class V, fields::Of<HmiConfig> C>
void visit_fields(V& v, C& c) {
  v.group("actuators", "the torso's two linear actuators", [&c](auto& g) {
    g.number("max_force_n", c.actuators.max_force_n, Range{0.0, 100.0, false, true},
             "per actuator (paper: 100 N)");
    g.number("ramp_in_s", c.actuators.ramp_in_s, Range{0.0, 10.0, false, true},
             "forces fade in: never a step");
    g.number("ramp_out_s", c.actuators.ramp_out_s, Range{0.0, 10.0, false, true},
             "forces fade out: never a step");
    g.scaled("max_sample_age_ms", "max_sample_age_s", c.max_sample_age_s, 1e-3,
             Range{0.0, 1000.0, false, true},
             "an older raw sample is an HMI device fault (ramp out, stop)");
  });
}

}  // namespace satyrr::hmi
