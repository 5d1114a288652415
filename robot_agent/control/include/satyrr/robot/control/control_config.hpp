#pragma once
// Settings of the balance controller (the `control:` section of robot_model.yaml, parsed by
// satyrr::robot_control_config: satyrr/robot/control/control_config_yaml.hpp), validated at
// setup. Every number's default and the reasoning behind it are next to it in
// deploy/config/robot_model.yaml.
#include <array>

#include "satyrr/robot/control/disturbance_observer.hpp"
#include "satyrr/robot/control/robot_model.hpp"

namespace satyrr::robot::control {

enum class GainSource { kDare, kFixed };

struct LqrConfig {
  GainSource source = GainSource::kDare;
  // Cost on q = [x_w - x_des, th - th_ref, xd_w - xd_des, thd - thd_ref] and on u (N^2).
  std::array<double, 4> q_diag{400.0, 100.0, 400.0, 1.0};
  double r = 0.02;
  // Fixed gain (source kFixed), u = -K q. The paper's K (T_s 1 ms, its own model).
  std::array<double, 4> k{-180.0, -640.0, -120.0, -70.0};
};

struct HeightConfig {
  double height_des_m = 0.22;        // hip-to-wheel distance h to hold
  double kp_nm_per_rad = 100.0;      // paper
  double kd_nm_s_per_rad = 1.0;      // paper
  // Lowest height the controller balances at (the e-stop's settle height): the balance gain
  // is scheduled over [min_height_m, height_des_m] (balance_gain.hpp).
  double min_height_m = 0.10;
  double max_rate_mps = 0.15;        // slew of the height reference
};

struct YawConfig {
  double kp_nm_per_rad = 1.0;        // paper
  double kd_nm_s_per_rad = 0.1;      // paper
  double max_error_rad = 0.5;        // gamma_des is dragged along beyond this (no wind-up)
};

struct ReferenceConfig {
  double top_speed_mps = 1.4;            // cap on xd_des (paper's top speed)
  double accel_limit_mps2 = 1.5;         // velocity mode slew rate of xd_des
  double jerk_limit_mps3 = 2.0;          // velocity mode slew rate of xdd_des (smooth lean)
  double lean_smoothing_s = 0.03;        // first-order lag on xdd_des: continuous lean rate
  double max_position_error_m = 0.25;    // x_des is dragged along beyond this (no wind-up)
  // While stopping (stop mode) the wheel overshoots the decelerating reference; a tighter
  // window keeps x_des with the robot, so it does not roll back to where x_des stopped.
  double stop_max_position_error_m = 0.05;
  double max_yaw_rate_radps = 2.0;
  double yaw_accel_limit_radps2 = 6.0;
  double max_tilt_rad = 0.087;           // acceleration mode |th_R^des| cap (5 deg)
  double tilt_rate_limit_radps = 0.5;    // acceleration mode slew of th_R^des
};

struct LimitConfig {
  double wheel_torque_nm = 24.0;
  double hip_torque_nm = 24.0;
  double speed_limit_radps = 30.0;       // no torque that drives a motor beyond this
};

struct EstimatorConfig {
  double imu_max_age_s = 0.05;           // older IMU samples flag imu_stale
  bool extrapolate_pitch = true;         // th = th_imu + thd_imu * age (age capped at max)
};

struct FallConfig {
  double pitch_limit_rad = 0.6;          // |th| beyond this latches `fallen`
  double damping_kd_nm_s_per_rad = 0.5;  // once fallen: all motors pure damping
};

struct ControlConfig {
  RobotModel model;                      // the controller's model (may differ from the plant)
  double loop_period_s = 1.0 / 833.0;
  LqrConfig lqr;
  HeightConfig height;
  YawConfig yaw;
  ReferenceConfig reference;
  LimitConfig limits;
  EstimatorConfig estimator;
  FallConfig fall;
  DisturbanceObserverConfig disturbance;  // disturbance_observer.hpp (force feedback, issue 19)

  // The model, then every range and cross-field rule of the `control:` section (against this
  // config's model); throws std::invalid_argument naming the field ("control.lqr.r") and the
  // value. BalanceController validates the config it is given.
  void validate() const;
};

// A config with every default for `model` (tests, tools).
ControlConfig default_control_config(const RobotModel& model);

}  // namespace satyrr::robot::control
