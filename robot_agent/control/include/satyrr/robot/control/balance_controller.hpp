#pragma once
// BalanceController: the facade the robot agent calls once per loop step.
//
//   ControlConfig cfg = parse_control_config(root.section("control"),
//                                            parse_robot_model(root.section("model")));
//   BalanceController ctl(cfg);          // designs K (DARE or fixed); throws on bad config
//   loop: motors.cycle(cmd, now, reading); imu.poll(now, imu_sample);
//         ctl.step({reading, imu_sample, reference_command, now, period_s}, out);
//         cmd = out.command;             // sent by the next cycle()
//
// One step: estimate (state_estimator.hpp) -> reference (reference_generator.hpp) ->
//   u = u_ff - K (q - q_ref),  q = [x_w, th, xd_w, thd],  q_ref = [x_des, th_ref, xd_des, thd_ref],
//   u_ff = m_x xdd_des + m_o L thdd_ref          (inverse of the linear model)
//   tau_wheel_L = u r / 2 - tau_yaw,  tau_wheel_R = u r / 2 + tau_yaw  (tau_yaw gets only the
//   torque the balance part leaves: balance first), hips from the height PD;
//   limits: |tau| <= limit per motor, and no torque that drives a motor faster than
//   speed_limit (linearly derated over the last 10 %).
// Height: the reference slews at height.max_rate toward command.height_m (NaN: height_des),
//   clamped to [height.min_height, height_des]; K is the gain schedule's at the measured
//   height (balance_gain.hpp), u_ff's model at the measured height too.
// Disturbance: the observer (disturbance_observer.hpp) runs on the step's estimate and the
// wheel torques the motors report (it restarts while the estimate is invalid or fallen).
// Fall: |th| > fall.pitch_limit latches `fallen`; from then on every motor gets pure
// damping (kd = fall.damping_kd, no torque) until reset(). Until the first IMU sample the
// output is the same damping command (estimate not valid), not latched.
// Motor commands are torque-only (kp = kd = 0, torque_ff = tau): the PDs run here at the
// loop rate, as in the paper. step() does not allocate, lock, log or throw.
#include <array>
#include <cstdint>

#include "satyrr/robot/control/balance_gain.hpp"
#include "satyrr/robot/control/disturbance_observer.hpp"
#include "satyrr/robot/control/reference_generator.hpp"
#include "satyrr/robot/control/state_estimator.hpp"
#include "satyrr/robot/imu.hpp"
#include "satyrr/robot/motor_set.hpp"

namespace satyrr::robot::control {

struct ControlInput {
  MotorSetReading motors;
  ImuSample imu;
  ReferenceCommand command;
  std::int64_t now_mono_ns = 0;  // same clock as the IMU sample stamps
  double dt_s = 0.0;             // time since the previous step (the loop period)
};

struct ControlStatus {
  StateEstimate estimate;     // pitch, pitch rate, x, xd, yaw, yaw rate, height, IMU age
  Reference reference;        // x_des, xd_des, tilt ref, yaw_des, yaw rate des, cap
  double height_des_m = 0.0;  // the height reference this step
  // The height reference reached the commanded height (command.height_m) and the measured
  // height settled there (within 1 cm, |rate| < 2 cm/s): the e-stop may damp now.
  bool height_settled = false;
  double wheel_force_n = 0.0;               // u after limits, (tau_L + tau_R) / r
  std::array<double, 2> wheel_torque_nm{};  // [left, right], as commanded
  std::array<double, 2> hip_torque_nm{};    // [left, right], as commanded
  bool fallen = false;
  bool wheel_torque_saturated = false;
  bool hip_torque_saturated = false;
  bool speed_limited = false;
  bool yaw_torque_limited = false;  // yaw got less than it asked (balance first)
  // External horizontal force on the body (disturbance_observer.hpp), from this step's
  // estimate and the motors' wheel torques; not valid until the estimate is, and after a fall.
  DisturbanceEstimate disturbance;
};

struct ControlOutput {
  MotorSetCommand command;
  ControlStatus status;
};

class BalanceController {
 public:
  // Throws std::invalid_argument when config.validate() does.
  explicit BalanceController(const ControlConfig& config);
  void step(const ControlInput& in, ControlOutput& out) noexcept;
  // Setup / recovery (not per step): clears `fallen`, re-latches the origin, references at rest.
  void reset() noexcept;

  const BalanceGain& gain() const { return gain_; }  // at height_des_m
  const BalanceGainSchedule& gain_schedule() const { return schedule_; }
  const ControlConfig& config() const { return cfg_; }

 private:
  double limit_torque(double tau_nm, double limit_nm, double speed_radps, bool& saturated,
                      bool& speed_limited) const noexcept;
  void damping_command(ControlOutput& out) const noexcept;

  ControlConfig cfg_;
  BalanceGain gain_;
  BalanceGainSchedule schedule_;
  double height_ref_m_ = 0.0;
  StateEstimator estimator_;
  ReferenceGenerator reference_;
  DisturbanceObserver disturbance_;
  bool fallen_ = false;
};

}  // namespace satyrr::robot::control
