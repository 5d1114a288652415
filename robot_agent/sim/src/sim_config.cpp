#include "satyrr/robot/sim/sim_config.hpp"

#include "satyrr/common/field_check.hpp"

namespace satyrr::robot::sim {

SimConfig default_sim_config(const control::RobotModel& model) {
  SimConfig c;
  c.plant = model;
  return c;
}

void SimConfig::validate() const {
  plant.validate("sim.plant");
  fields::validate_fields(*this, FieldCheck("sim"));
}

}  // namespace satyrr::robot::sim
