#include "presets.hpp"

#include <cmath>
#include <stdexcept>

#include "satyrr/experiment/experiment_config_yaml.hpp"

namespace satyrr::experiment {

Combination single_combination(const PresetOptions& o, const HarnessConfig& h) {
  Combination c;
  RunSpec& s = c.spec;
  if (o.course != "straight" && o.course != "cone")
    throw std::invalid_argument("course must be straight or cone");
  if (o.input != "hmi" && o.input != "joystick")
    throw std::invalid_argument("input must be hmi or joystick");
  if (o.mapping != "velocity" && o.mapping != "acceleration")
    throw std::invalid_argument("mapping must be velocity or acceleration");
  if (o.pilot != "a" && o.pilot != "b") throw std::invalid_argument("pilot must be a or b");
  s.course = load_course(o.course == "straight" ? h.course_straight : h.course_cone);
  s.input = o.input == "hmi" ? InputDevice::kHmi : InputDevice::kJoystick;
  s.mapping = o.mapping == "velocity" ? Mapping::kVelocity : Mapping::kAcceleration;
  s.robot_config = h.robot_config;
  s.hmi_config = h.hmi_config;
  s.pilot_profile = o.pilot == "a" ? h.pilot_a_profile : h.pilot_b_profile;
  s.pilot = o.pilot == "b" ? h.pilot_b_hmi
                           : (s.input == InputDevice::kHmi ? h.pilot_a_hmi : h.pilot_a_joystick);
  s.gain_scale = o.gain_scale;
  s.transport = h.transport;
  s.plant_integration_rate_hz = h.plant_integration_rate_hz;
  s.combination = o.input + "-" + o.mapping + "-" + o.course;
  if (o.pilot == "b") {
    const int pct = static_cast<int>(std::lround((o.gain_scale - 1.0) * 100.0));
    s.combination =
        (pct == 0 ? std::string("B-fixed") : "B-var+" + std::to_string(pct) + "%") + "-" + o.course;
  }
  return c;
}

std::vector<Combination> preset_combinations(const std::string& name, const HarnessConfig& h) {
  std::vector<Combination> out;
  if (name == "paper-exp1") {
    for (const char* course : {"straight", "cone"}) {
      for (const char* input : {"hmi", "joystick"}) {
        for (const char* mapping : {"velocity", "acceleration"}) {
          out.push_back(single_combination({course, input, mapping, "a", 1.0}, h));
        }
      }
    }
  } else if (name == "paper-exp2") {
    for (const char* course : {"straight", "cone"}) {
      for (const double k : {1.0, 1.10, 1.25, 1.35})
        out.push_back(single_combination({course, "hmi", "velocity", "b", k}, h));
    }
  } else {
    throw std::invalid_argument("unknown preset '" + name + "' (paper-exp1, paper-exp2)");
  }
  return out;
}

}  // namespace satyrr::experiment
