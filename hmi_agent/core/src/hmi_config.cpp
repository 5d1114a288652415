#include "satyrr/hmi/hmi_config.hpp"

#include "satyrr/common/field_check.hpp"

namespace satyrr::hmi {

void HmiConfig::validate() const {
  plate.validate();
  torso.validate();
  fields::validate_fields(*this, FieldCheck(""));
  force_feedback.validate();
  pilot.validate();
}

}  // namespace satyrr::hmi
