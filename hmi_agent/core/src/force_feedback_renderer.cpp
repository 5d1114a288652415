#include "satyrr/hmi/force_feedback_renderer.hpp"

#include "satyrr/common/field_check.hpp"

namespace satyrr::hmi {

void ForceFeedbackConfig::validate() const {
  const FieldCheck f("force_feedback");
  f.range("gain", gain, Range::closed(0.0, 10.0));
  f.range("max_age_s", max_age_s, Range{0.0, 1.0, false, true});
  f.range("ramp_in_s", ramp_in_s, Range::non_negative());
  f.range("ramp_out_s", ramp_out_s, Range::non_negative());
  f.range("max_rate_n_per_s", max_rate_n_per_s, Range::positive());
  f.range("passivity_tolerance_j", passivity_tolerance_j, Range::non_negative());
  f.range("port_rate_hz", port_rate_hz, Range::closed(10.0, 1000.0));
}

std::unique_ptr<ForceFeedbackRenderer> make_force_feedback_renderer(const ForceFeedbackConfig& c) {
  if (c.renderer == ForceFeedbackConfig::Renderer::kDirect) return std::make_unique<DirectWrenchRenderer>(c.gain);
  return std::make_unique<NullForceFeedbackRenderer>();
}

}  // namespace satyrr::hmi
