#pragma once
// The experiment harness's settings (deploy/experiments/harness.yaml, parsed by
// experiment_config_yaml.hpp): the agents' configuration files it builds the chain from, the
// plant's integration rate (chosen by convergence: tests/experiment), the transport model
// and the pilot models.
#include <string>

#include "satyrr/experiment/pilot_model.hpp"
#include "satyrr/experiment/transport_model.hpp"

namespace satyrr::experiment {

struct HarnessConfig {
  std::string robot_config;                      // robot_agent's file (absolute after loading)
  std::string hmi_config;                        // hmi_agent's file
  std::string pilot_a_profile, pilot_b_profile;  // the HMI's pilot profiles (mapping gains)
  std::string course_straight, course_cone;      // course files
  double plant_integration_rate_hz = 833.0;
  TransportParams transport;
  PilotParams pilot_a_hmi, pilot_a_joystick, pilot_b_hmi;
  double paper_oscillation_actuation_delay_s = 0.012;  // the "paper-matching" profile
  double paper_oscillation_wheel_coulomb_nm = 0.3;
  void validate() const;
};

}  // namespace satyrr::experiment
