#include "satyrr/hmi/hmi_config.hpp"

#include "satyrr/common/field_check.hpp"

namespace satyrr::hmi {

void HmiConfig::validate() const {
  plate.validate();
  torso.validate();
  const FieldCheck a("actuators");
  a.range("max_force_n", actuators.max_force_n, Range{0.0, 100.0, false, true});
  a.range("ramp_in_s", actuators.ramp_in_s, Range{0.0, 10.0, false, true});
  a.range("ramp_out_s", actuators.ramp_out_s, Range{0.0, 10.0, false, true});
  FieldCheck("").range("max_sample_age_s", max_sample_age_s, Range{0.0, 1.0, false, true});
  force_feedback.validate();
  pilot.validate();
}

}  // namespace satyrr::hmi
