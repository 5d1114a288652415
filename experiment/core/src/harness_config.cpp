#include "satyrr/experiment/harness_config.hpp"

#include "satyrr/common/field_check.hpp"

namespace satyrr::experiment {

void HarnessConfig::validate() const { fields::validate_fields(*this, FieldCheck("harness")); }

}  // namespace satyrr::experiment
