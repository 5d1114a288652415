#include "satyrr/hmi/pilot_profile.hpp"

#include "satyrr/common/field_check.hpp"

namespace satyrr::hmi {

void PilotProfile::validate() const {
  const FieldCheck f("pilot");
  fields::validate_fields(*this, f);
  velocity.validate(f.name_of("velocity"));
  f.require(velocity.output_max <= 1.4, "velocity.output_max",
            "exceeds the robot's top speed, 1.4 m/s");
  yaw.validate(f.name_of("yaw"));
  tilt.validate(f.name_of("tilt"));
  // w*dt <= 0.5 at 1 kHz keeps the semi-implicit integration of the filter well damped.
  f.range("tilt_derivative_cutoff_hz", tilt_derivative_cutoff_hz, Range{0.0, 80.0, false, true});
}

}  // namespace satyrr::hmi
