#pragma once
// The experiment harness's settings (deploy/experiments/harness.yaml, parsed by
// experiment_config_yaml.hpp): the agents' configuration files it builds the chain from, the
// plant's integration rate (chosen by convergence: tests/experiment), the transport model
// and the pilot models.
#include <string>

#include "satyrr/common/config_fields.hpp"
#include "satyrr/common/range.hpp"
#include "satyrr/experiment/pilot_model.hpp"
#include "satyrr/experiment/transport_model.hpp"

namespace satyrr::experiment {

struct HarnessConfig {
  // Paths relative to harness.yaml's folder (absolute after loading).
  std::string robot_config = "../config/robot.yaml";              // robot_agent's file
  std::string hmi_config = "../config/hmi.yaml";                  // hmi_agent's file
  std::string pilot_a_profile = "../config/pilots/pilot_a.yaml";  // the HMI's pilot profiles
  std::string pilot_b_profile = "../config/pilots/pilot_b.yaml";
  std::string course_straight = "straight_line.yaml";  // course files
  std::string course_cone = "three_cone_weave.yaml";
  double plant_integration_rate_hz = 833.0;
  TransportParams transport;
  PilotParams pilot_a_hmi, pilot_a_joystick, pilot_b_hmi;
  double paper_oscillation_actuation_delay_s = 0.012;  // the "paper-matching" profile
  double paper_oscillation_wheel_coulomb_nm = 0.3;
  // Throws std::invalid_argument naming the field ("harness.pilots.pilot_a_hmi.max_lean_m").
  void validate() const;
};

// The field table of harness.yaml (its top level): each key once; the member initialisers are
// the defaults (the paths relative to the file's folder, made absolute by load_harness_config).
template <class V, fields::Of<HarnessConfig> C>
void visit_fields(V& v, C& c) {
  v.string("robot_config", c.robot_config,
           "robot_agent's file (relative to this file's folder, made absolute)");
  v.string("hmi_config", c.hmi_config, "hmi_agent's file");
  v.string("pilot_a_profile", c.pilot_a_profile, "pilot A's HMI pilot profile (mapping gains)");
  v.string("pilot_b_profile", c.pilot_b_profile, "pilot B's HMI pilot profile");
  v.string("course_straight", c.course_straight, "the straight-line course");
  v.string("course_cone", c.course_cone, "the cone course");
  // One RK4 step per 833 Hz robot tick at least: the lowest rate the convergence test
  // (tests/experiment/plant_rate_convergence_test.cpp) has evidence for.
  v.number("plant_integration_rate_hz", c.plant_integration_rate_hz, Range::closed(833.0, 1e6),
           "RK4 rate of the plant: at least one step per 833 Hz robot tick (convergence test)");
  v.section("transport", c.transport, "the link between the HMI and the robot");
  v.group("pilots", "the pilot models", [&c](auto& g) {
    g.section("pilot_a_hmi", c.pilot_a_hmi, "pilot A on the HMI");
    g.section("pilot_a_joystick", c.pilot_a_joystick, "pilot A on the joystick");
    g.section("pilot_b_hmi", c.pilot_b_hmi, "pilot B on the HMI");
  });
  v.group("paper_oscillation", "the paper-matching standing oscillation profile", [&c](auto& g) {
    g.number("actuation_delay_s", c.paper_oscillation_actuation_delay_s, Range::closed(0.0, 0.03),
             "actuation delay of the profile");
    g.number("wheel_coulomb_friction_nm", c.paper_oscillation_wheel_coulomb_nm,
             Range::closed(0.0, 5.0), "wheel Coulomb friction of the profile");
  });
}

}  // namespace satyrr::experiment
