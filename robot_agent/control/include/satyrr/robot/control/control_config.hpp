#pragma once
// Settings of the balance controller (the `control:` section of robot_model.yaml, parsed by
// satyrr::robot_control_config: satyrr/robot/control/control_config_yaml.hpp), validated at
// setup. Each key is written once, in the field tables at the end of this file (key, member,
// range, why: the YAML reader, validate() and the generated example walk them;
// satyrr/common/config_fields.hpp); the member initialisers (and default_control_config()
// for the model-dependent ones) are the defaults. The sources of the numbers are in
// deploy/config/robot_model.yaml.
#include <array>

#include "satyrr/common/config_fields.hpp"
#include "satyrr/common/range.hpp"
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
  double height_des_m = 0.22;    // hip-to-wheel distance h to hold
  double kp_nm_per_rad = 100.0;  // paper
  double kd_nm_s_per_rad = 1.0;  // paper
  // Lowest height the controller balances at (the e-stop's settle height): the balance gain
  // is scheduled over [min_height_m, height_des_m] (balance_gain.hpp).
  double min_height_m = 0.10;
  double max_rate_mps = 0.15;  // slew of the height reference
};

struct YawConfig {
  double kp_nm_per_rad = 1.0;    // paper
  double kd_nm_s_per_rad = 0.1;  // paper
  double max_error_rad = 0.5;    // gamma_des is dragged along beyond this (no wind-up)
};

struct ReferenceConfig {
  double top_speed_mps = 1.4;          // cap on xd_des (paper's top speed)
  double accel_limit_mps2 = 1.5;       // velocity mode slew rate of xd_des
  double jerk_limit_mps3 = 2.0;        // velocity mode slew rate of xdd_des (smooth lean)
  double lean_smoothing_s = 0.03;      // first-order lag on xdd_des: continuous lean rate
  double max_position_error_m = 0.25;  // x_des is dragged along beyond this (no wind-up)
  // While stopping (stop mode) the wheel overshoots the decelerating reference; a tighter
  // window keeps x_des with the robot, so it does not roll back to where x_des stopped.
  double stop_max_position_error_m = 0.05;
  double max_yaw_rate_radps = 2.0;
  double yaw_accel_limit_radps2 = 6.0;
  double max_tilt_rad = 0.087;         // acceleration mode |th_R^des| cap (5 deg)
  double tilt_rate_limit_radps = 0.5;  // acceleration mode slew of th_R^des
};

struct LimitConfig {
  double wheel_torque_nm = 24.0;
  double hip_torque_nm = 24.0;
  double speed_limit_radps = 30.0;  // no torque that drives a motor beyond this
};

struct EstimatorConfig {
  double imu_max_age_s = 0.05;    // older IMU samples flag imu_stale
  bool extrapolate_pitch = true;  // th = th_imu + thd_imu * age (age capped at max)
};

struct FallConfig {
  double pitch_limit_rad = 0.6;          // |th| beyond this latches `fallen`
  double damping_kd_nm_s_per_rad = 0.5;  // once fallen: all motors pure damping
};

struct ControlConfig {
  RobotModel model;  // the controller's model (may differ from the plant)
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

inline constexpr fields::Named<GainSource> kGainSourceNames[] = {{"dare", GainSource::kDare},
                                                                 {"fixed", GainSource::kFixed}};

template <class V, fields::Of<LqrConfig> C>
void visit_fields(V& v, C& c) {
  v.choice("gain_source", c.source, kGainSourceNames,
           "dare: K from q_diag and r for this model; fixed: k as given");
  v.numbers("q_diag", c.q_diag, Range::non_negative(),
            "cost on [x_w - x_des (m), theta (rad), xd_w (m/s), thetad (rad/s)]");
  v.number("r", c.r, Range::positive(), "cost on u, the wheel force (N)");
  v.numbers("k", c.k, Range::any(), "gain_source fixed: u = -K q (the paper's K, T_s 1 ms)");
}
// The pitch weight must be positive.
void check_rules(const LqrConfig& c, const fields::RuleCheck& r);

template <class V, fields::Of<HeightConfig> C>
void visit_fields(V& v, C& c) {
  v.number("height_des_m", c.height_des_m, Range::positive(),
           "hip-to-wheel distance to hold (default model.nominal_height_m)");
  v.number("kp_nm_per_rad", c.kp_nm_per_rad, Range::non_negative(), "paper");
  v.number("kd_nm_s_per_rad", c.kd_nm_s_per_rad, Range::non_negative(), "paper");
  v.number("min_height_m", c.min_height_m, Range::positive(),
           "e-stop settle height; the balance gain is scheduled over [min, height_des]");
  v.number("max_rate_mps", c.max_rate_mps, Range::closed(0.01, 1.0),
           "slew of the height reference (0.8 s down)");
}

template <class V, fields::Of<YawConfig> C>
void visit_fields(V& v, C& c) {
  v.number("kp_nm_per_rad", c.kp_nm_per_rad, Range::non_negative(), "paper");
  v.number("kd_nm_s_per_rad", c.kd_nm_s_per_rad, Range::non_negative(), "paper");
  v.number("max_error_rad", c.max_error_rad, Range::positive(),
           "gamma_des is dragged along beyond this (no wind-up)");
}

template <class V, fields::Of<ReferenceConfig> C>
void visit_fields(V& v, C& c) {
  v.number("top_speed_mps", c.top_speed_mps, Range::positive(),
           "cap on xd_des in every state (the paper's top speed); <= 0.9 x motor speed x r");
  v.number("accel_limit_mps2", c.accel_limit_mps2, Range::positive(),
           "velocity mode slew rate of xd_des");
  v.number("jerk_limit_mps3", c.jerk_limit_mps3, Range::positive(),
           "velocity mode slew of xdd_des: sets the lean rate, so the wheel overshoot");
  v.number("lean_smoothing_s", c.lean_smoothing_s, Range::closed(0.0, 0.2),
           "first-order lag on xdd_des: the lean rate never steps");
  v.number("max_position_error_m", c.max_position_error_m, Range::positive(),
           "x_des is dragged along beyond this (no wind-up)");
  v.number("stop_max_position_error_m", c.stop_max_position_error_m, Range::positive(),
           "stop mode: at most this much roll-back after a stop");
  v.number("max_yaw_rate_radps", c.max_yaw_rate_radps, Range::positive(), "cap on the yaw rate");
  v.number("yaw_accel_limit_radps2", c.yaw_accel_limit_radps2, Range::positive(),
           "slew of the yaw rate reference");
  v.number("max_tilt_rad", c.max_tilt_rad, Range::closed(0.0, 0.35),
           "acceleration mode |th_R^des| cap (5 deg; the paper's pilot used 1.5 deg at most)");
  v.number("tilt_rate_limit_radps", c.tilt_rate_limit_radps, Range::positive(),
           "acceleration mode slew of th_R^des");
}
// The stop window inside the normal one.
void check_rules(const ReferenceConfig& c, const fields::RuleCheck& r);

template <class V, fields::Of<LimitConfig> C>
void visit_fields(V& v, C& c) {
  v.number("wheel_torque_nm", c.wheel_torque_nm, Range::positive(),
           "<= model.motor_peak_torque_nm (default: it)");
  v.number("hip_torque_nm", c.hip_torque_nm, Range::positive(),
           "<= model.motor_peak_torque_nm (default: it)");
  v.number("speed_limit_radps", c.speed_limit_radps, Range::positive(),
           "no torque that drives a motor beyond this (default model.motor_max_speed_radps)");
}

template <class V, fields::Of<EstimatorConfig> C>
void visit_fields(V& v, C& c) {
  v.number("imu_max_age_s", c.imu_max_age_s, Range::positive(),
           "VN-100 at 200 Hz: older samples (10 missed) flag imu_stale");
  v.boolean("extrapolate_pitch", c.extrapolate_pitch, "theta += thetad x sample age");
}

template <class V, fields::Of<FallConfig> C>
void visit_fields(V& v, C& c) {
  v.number("pitch_limit_rad", c.pitch_limit_rad, Range::closed(0.05, 1.5),
           "|theta| beyond this latches fallen (~35 deg is not recoverable with 24 N m)");
  v.number("damping_kd_nm_s_per_rad", c.damping_kd_nm_s_per_rad, Range::non_negative(),
           "once fallen: all motors pure damping");
}

template <class V, fields::Of<ControlConfig> C>
void visit_fields(V& v, C& c) {
  v.reciprocal("loop_rate_hz", "loop_period_s", c.loop_period_s, Range::closed(50.0, 10000.0),
               "controller rate (paper: 833 Hz; the DARE uses this period, ZOH)");
  v.section("lqr", c.lqr, "wheeled-inverted-pendulum LQR");
  v.section("height", c.height, "height PD on the hips");
  v.section("yaw", c.yaw, "yaw PD on the wheel torque difference");
  v.section("reference", c.reference, "reference generator");
  v.section("limits", c.limits, "torque and speed limits");
  v.section("estimator", c.estimator, "state estimator");
  v.section("fall", c.fall, "fall detection");
  v.section("disturbance", c.disturbance,
            "external horizontal force on the body (force feedback, FORCE_FEEDBACK.md)");
}
// Against the config's model: height inside the leg's reach, top speed below the wheel
// speed, torque limits within the motor's; the observer's bandwidth at the loop period.
void check_rules(const ControlConfig& c, const fields::RuleCheck& r);

}  // namespace satyrr::robot::control
