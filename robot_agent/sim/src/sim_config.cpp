#include "satyrr/robot/sim/sim_config.hpp"

#include "satyrr/common/field_check.hpp"

namespace satyrr::robot::sim {

SimConfig default_sim_config(const control::RobotModel& model) {
  SimConfig c;
  c.plant = model;
  return c;
}

void check_rules(const MujocoSimConfig& c, const fields::RuleCheck& r) {
  r.require(c.contact_time_constant_s >= 2.0 * c.timestep_s, "contact_time_constant_s",
            "must be at least 2 x timestep_s (a contact softer than two steps is not resolved)");
}

void SimConfig::validate() const {
  plant.validate("sim.plant");
  fields::validate_fields(*this, FieldCheck("sim"));
}

}  // namespace satyrr::robot::sim
