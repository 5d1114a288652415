#include "satyrr/experiment/harness_config.hpp"

#include "satyrr/common/field_check.hpp"

namespace satyrr::experiment {

void HarnessConfig::validate() const {
  const FieldCheck f("harness");
  // One RK4 step per 833 Hz robot tick at least: the lowest rate the convergence test
  // (tests/experiment/plant_rate_convergence_test.cpp) has evidence for.
  f.range("plant_integration_rate_hz", plant_integration_rate_hz, Range::closed(833.0, 1e6));
  transport.validate();
  pilot_a_hmi.validate();
  pilot_a_joystick.validate();
  pilot_b_hmi.validate();
  f.range("paper_oscillation.actuation_delay_s", paper_oscillation_actuation_delay_s,
          Range::closed(0.0, 0.03));
  f.range("paper_oscillation.wheel_coulomb_friction_nm", paper_oscillation_wheel_coulomb_nm,
          Range::closed(0.0, 5.0));
}

}  // namespace satyrr::experiment
