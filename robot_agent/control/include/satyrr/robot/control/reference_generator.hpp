#pragma once
// Reference generator (paper §IV-C, §V).
//
// Velocity mode: a profile slews toward clamp(v_cmd, +-cap) with |xdd| <= accel_limit and
//   |xddd| <= jerk_limit (the approach curve a = sqrt(2 j |e|) avoids overshoot; a command
//   that steps back onto a profile still accelerating toward it is passed by ~a^2 / 2j and
//   returned to, never beyond a command in force before: the jerk limit holds always); xd_des
//   follows it through a first-order lag of its acceleration (lean_smoothing_s), so the
//   lean-rate reference is continuous and the lean's acceleration finite (feed-forward,
//   |tilt_accel| <= (1 + kappa) 2 jerk_limit / (lean_smoothing_s g)).
//   In a supervisor's stop and the approach of a lowered cap the profile is the body's
//   (body_xd_mps) and the wheel's xd_des runs L tilt_rate behind it (the pendulum's
//   non-minimum phase: the wheel surges ahead while the body leans back).
// Acceleration mode: theta_R^des (slewed at tilt_rate_limit, capped at max_tilt) gives
//   xdd_des = g th - (m_o L^2 + I_o)/(m_o L) thdd        (accEqn)
//   integrated on the robot to xd_des (capped at +-cap) and x_des.
// Both: x_des integrates xd_des and is dragged along to stay within max_position_error of
//   the estimate; gamma_des integrates the slewed yaw rate, dragged likewise.
// Tilt reference for the LQR: the lean the controller's model needs for xdd_des,
//   tilt = th_des + kappa xdd_des / g, kappa = c r m_x / (m_o L)   (0 for eq. (1) as printed),
//   so with c = 0 and a steady tilt command the LQR tracks theta_R^des itself.
// cap = min(top_speed, command.speed_cap_mps), a cap <= 0 or NaN holding xd_des at 0.
// Stop (command.stop): xd_des ramps to 0 with the command's StopProfile (deceleration and
// jerk limit, each 0 = the velocity-mode limit) in any mode: the profile replaces the
// velocity-mode limits, so an e-stop decelerates at its own 2 m/s^2 even when velocity mode
// is limited to less. A lowered cap is approached with the same profile.
// Non-finite command fields count as an invalid command. update() is allocation-free and
// noexcept.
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
  struct Limits {
    double accel_mps2;
    double jerk_mps3;
  };
  Limits limits_of(const StopProfile& p) const noexcept;
  void velocity_slew(double target_mps, Limits lim, double dt_s, bool body_profile) noexcept;
  void acceleration_step(const TeleopSetpoint& command, bool usable, double cap, Limits cap_lim,
                         double dt_s) noexcept;

  ReferenceConfig cfg_;
  double max_yaw_error_rad_ = 0.5;
  WipParams wip_;
  double kappa_ = 0.0;
  Reference ref_;
  double velocity_target_mps_ = 0.0;  // held across invalid commands
  double yaw_rate_target_radps_ = 0.0;
  double tilt_des_rad_ = 0.0;  // theta_R^des state (acceleration mode)
  // Velocity mode / stops: the jerk-limited profile, then a first-order lag on its
  // acceleration (lean_smoothing_s) is the reference.
  bool slewing_ = false;
  double profile_v_mps_ = 0.0;
  double profile_a_mps2_ = 0.0;
  double body_v_mps_ = 0.0;  // the lagged profile: the body's speed (the wheel's is xd_des)
  double jerk_out_mps3_ = 0.0;
  TeleopMode mode_ = TeleopMode::kStop;  // last valid mode
};

}  // namespace satyrr::robot::control
