#include "satyrr/robot/control/balance_controller.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace sc = satyrr::robot::control;
using satyrr::robot::index;
using satyrr::robot::Motor;

namespace {

sc::ControlInput upright_input(double pitch_rad) {
  const sc::RobotModel m;
  sc::ControlInput in;
  in.dt_s = 1.0 / 833.0;
  in.now_mono_ns = 1'000'000'000;
  in.imu.valid = true;
  in.imu.pitch_rad = pitch_rad;
  in.imu.sample_stamp_mono_ns = in.now_mono_ns;
  const double th1 = sc::hip_angle_for_height_rad(m, m.nominal_height_m);
  in.motors.motors[index(Motor::kHipLeft)].position_rad = th1;
  in.motors.motors[index(Motor::kHipRight)].position_rad = th1;
  in.command.valid = true;
  return in;
}

}  // namespace

TEST(BalanceController, forward_lean_drives_both_wheels_forward_and_hips_hold_the_body) {
  sc::BalanceController ctl(sc::default_control_config(sc::RobotModel{}));
  sc::ControlOutput out;
  ctl.step(upright_input(0.05), out);
  EXPECT_GT(out.status.wheel_torque_nm[0], 0.0);
  EXPECT_NEAR(out.status.wheel_torque_nm[0], out.status.wheel_torque_nm[1], 1e-9);
  const sc::RobotModel m;
  const double th1 = sc::hip_angle_for_height_rad(m, m.nominal_height_m);
  EXPECT_NEAR(out.status.hip_torque_nm[0],
              -m.body_mass_kg * m.gravity_mps2 * m.leg_link_length_m * std::sin(th1), 1e-9)
      << "at the desired height only the gravity feedforward J_c^T F_g remains";
  EXPECT_EQ(out.command.motors[index(Motor::kWheelLeft)].kp_nm_per_rad, 0.0);
}

TEST(BalanceController, yaw_error_turns_with_differential_wheel_torque) {
  sc::BalanceController ctl(sc::default_control_config(sc::RobotModel{}));
  sc::ControlInput in = upright_input(0.0);
  sc::ControlOutput out;
  ctl.step(in, out);                                               // latch origin
  in.motors.motors[index(Motor::kWheelRight)].position_rad = 0.2;  // yawed left
  ctl.step(in, out);
  EXPECT_GT(out.status.estimate.yaw_rad, 0.0);
  EXPECT_LT(out.status.wheel_torque_nm[1] - out.status.wheel_torque_nm[0], 0.0)
      << "a positive yaw error is corrected by more torque on the left wheel";
}

TEST(BalanceController, torque_limits_hold_and_flag_saturation) {
  sc::BalanceController ctl(sc::default_control_config(sc::RobotModel{}));
  sc::ControlOutput out;
  sc::ControlInput falling = upright_input(0.5);
  falling.imu.pitch_rate_radps = 10.0;
  ctl.step(falling, out);
  for (double t : out.status.wheel_torque_nm) EXPECT_LE(std::abs(t), 24.0);
  EXPECT_TRUE(out.status.wheel_torque_saturated);
  sc::ControlInput fast = upright_input(0.3);
  fast.motors.motors[index(Motor::kWheelLeft)].velocity_radps = 29.9;
  fast.motors.motors[index(Motor::kWheelRight)].velocity_radps = 29.9;
  ctl.step(fast, out);
  EXPECT_TRUE(out.status.speed_limited);
  EXPECT_LT(out.status.wheel_torque_nm[0], 1.0)
      << "no torque that drives the wheel past its speed limit";
}

TEST(BalanceController, beyond_fall_pitch_latches_fallen_and_damps_every_motor) {
  sc::BalanceController ctl(sc::default_control_config(sc::RobotModel{}));
  sc::ControlOutput out;
  ctl.step(upright_input(0.8), out);
  EXPECT_TRUE(out.status.fallen);
  ctl.step(upright_input(0.0), out);
  EXPECT_TRUE(out.status.fallen) << "fallen is latched until reset()";
  for (const auto& m : out.command.motors) {
    EXPECT_EQ(m.torque_ff_nm, 0.0);
    EXPECT_GT(m.kd_nm_s_per_rad, 0.0);
  }
  ctl.reset();
  ctl.step(upright_input(0.0), out);
  EXPECT_FALSE(out.status.fallen);
}

TEST(BalanceController, no_imu_sample_yet_gives_damping_and_invalid_estimate) {
  sc::BalanceController ctl(sc::default_control_config(sc::RobotModel{}));
  sc::ControlInput in = upright_input(0.0);
  in.imu.valid = false;
  sc::ControlOutput out;
  ctl.step(in, out);
  EXPECT_FALSE(out.status.estimate.valid);
  EXPECT_FALSE(out.status.fallen);
  EXPECT_EQ(out.command.motors[index(Motor::kWheelLeft)].torque_ff_nm, 0.0);
}

TEST(StateEstimator, wheel_angle_relative_to_body_plus_pitch_gives_x_and_old_imu_is_extrapolated) {
  const sc::ControlConfig cfg = sc::default_control_config(sc::RobotModel{});
  sc::StateEstimator est(cfg);
  sc::ControlInput in = upright_input(0.0);
  est.update(in.motors, in.imu, in.now_mono_ns);  // origin
  // Body pitched forward by 0.1 rad without the wheel rolling: relative angle -0.1.
  in.imu.pitch_rad = 0.1;
  in.motors.motors[index(Motor::kWheelLeft)].position_rad = -0.1;
  in.motors.motors[index(Motor::kWheelRight)].position_rad = -0.1;
  EXPECT_NEAR(est.update(in.motors, in.imu, in.now_mono_ns).x_m, 0.0, 1e-12);
  in.motors.motors[index(Motor::kWheelLeft)].position_rad = 0.9;
  in.motors.motors[index(Motor::kWheelRight)].position_rad = 0.9;
  EXPECT_NEAR(est.update(in.motors, in.imu, in.now_mono_ns).x_m, 1.0 * cfg.model.wheel_radius_m,
              1e-12);
  in.imu.pitch_rate_radps = 1.0;
  const auto& e = est.update(in.motors, in.imu, in.now_mono_ns + 4'000'000);
  EXPECT_NEAR(e.imu_age_s, 0.004, 1e-12);
  EXPECT_NEAR(e.pitch_rad, 0.104, 1e-12) << "pitch extrapolated over the sample's age";
  EXPECT_FALSE(e.imu_stale);
  EXPECT_TRUE(est.update(in.motors, in.imu, in.now_mono_ns + 100'000'000).imu_stale);
}
