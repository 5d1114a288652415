#pragma once
// Reference generator (paper §IV-C, §V).
//
// Velocity mode: xd_des slews toward clamp(v_cmd, +-cap) with |xdd| <= accel_limit and
//   |xddd| <= jerk_limit (the approach curve a = sqrt(2 j |e|) avoids overshoot).
// Acceleration mode: theta_R^des (slewed at tilt_rate_limit, capped at max_tilt) gives
//   xdd_des = g th - (m_o L^2 + I_o)/(m_o L) thdd        (accEqn)
//   integrated on the robot to xd_des (capped at +-cap) and x_des.
// Both: x_des integrates xd_des and is dragged along to stay within max_position_error of
//   the estimate; gamma_des integrates the slewed yaw rate, dragged likewise.
// Tilt reference for the LQR: the lean the controller's model needs for xdd_des,
//   tilt = th_des + kappa xdd_des / g, kappa = c r m_x / (m_o L)   (0 for eq. (1) as printed),
//   so with c = 0 and a steady tilt command the LQR tracks theta_R^des itself.
// cap = min(top_speed, command.speed_cap_mps when > 0). Non-finite command fields count as
// an invalid command. update() is allocation-free and noexcept.
#include "satyrr/robot/control/control_config.hpp"
#include "satyrr/robot/control/reference.hpp"
#include "satyrr/robot/control/wip_model.hpp"

namespace satyrr::robot::control {

class ReferenceGenerator {
 public:
  explicit ReferenceGenerator(const ControlConfig& config);
  // Restart at rest at the given position and yaw.
  void reset(double x_m, double yaw_rad) noexcept;
  const Reference& update(const ReferenceCommand& command, double x_est_m, double yaw_est_rad,
                          double dt_s) noexcept;
  const Reference& reference() const { return ref_; }

 private:
  void velocity_slew(double target_mps, double dt_s) noexcept;
  void acceleration_step(const TeleopSetpoint& command, bool usable, double cap, double dt_s) noexcept;

  ReferenceConfig cfg_;
  double max_yaw_error_rad_ = 0.5;
  WipParams wip_;
  double kappa_ = 0.0;
  Reference ref_;
  double velocity_target_mps_ = 0.0;   // held across invalid commands
  double yaw_rate_target_radps_ = 0.0;
  double tilt_des_rad_ = 0.0;          // theta_R^des state (acceleration mode)
  TeleopMode mode_ = TeleopMode::kStop;  // last valid mode
};

}  // namespace satyrr::robot::control
