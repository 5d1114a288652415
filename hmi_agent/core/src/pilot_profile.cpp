#include "satyrr/hmi/pilot_profile.hpp"

#include "satyrr/common/field_check.hpp"

namespace satyrr::hmi {

void PilotProfile::validate() const {
  const FieldCheck f("pilot");
  f.range("theta_h_max_rad", theta_h_max_rad, Range{0.0, 0.6, false, true});
  f.range("pivot_height_m", pivot_height_m, Range::closed(0.5, 2.0));
  velocity.validate(f.name_of("velocity"));
  f.require(velocity.output_max <= 1.4, "velocity.output_max",
            "exceeds the robot's top speed, 1.4 m/s");
  yaw.validate(f.name_of("yaw"));
  tilt.validate(f.name_of("tilt"));
  // w*dt <= 0.5 at 1 kHz keeps the semi-implicit integration of the filter well damped.
  f.range("tilt_derivative_cutoff_hz", tilt_derivative_cutoff_hz, Range{0.0, 80.0, false, true});
  const FieldCheck sp = f.at("spring");
  sp.range("stiffness_px_npm", spring.stiffness_px_npm, Range::non_negative());
  sp.range("stiffness_gamma_nmprad", spring.stiffness_gamma_nmprad, Range::non_negative());
  sp.range("damping_px_nspm", spring.damping_px_nspm, Range::non_negative());
  sp.range("damping_gamma_nmsprad", spring.damping_gamma_nmsprad, Range::non_negative());
  sp.range("rest_px_m", spring.rest_px_m, Range::closed(-0.2, 0.2));
  sp.range("rest_gamma_rad", spring.rest_gamma_rad, Range::closed(-0.5, 0.5));
  sp.range("velocity_filter_cutoff_hz", spring.velocity_filter_cutoff_hz,
           Range{0.0, 200.0, false, true});
}

}  // namespace satyrr::hmi
