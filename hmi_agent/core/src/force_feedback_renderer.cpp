#include "satyrr/hmi/force_feedback_renderer.hpp"

#include "satyrr/common/field_check.hpp"

namespace satyrr::hmi {

void ForceFeedbackConfig::validate() const {
  fields::validate_fields(*this, FieldCheck("force_feedback"));
}

std::unique_ptr<ForceFeedbackRenderer> make_force_feedback_renderer(const ForceFeedbackConfig& c) {
  if (c.renderer == ForceFeedbackConfig::Renderer::kDirect)
    return std::make_unique<DirectWrenchRenderer>(c.gain);
  return std::make_unique<NullForceFeedbackRenderer>();
}

}  // namespace satyrr::hmi
