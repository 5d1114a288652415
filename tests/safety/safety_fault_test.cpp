// Device faults, falls and the controller going away: each to a documented state/reason.
#include "safety_fixture.hpp"

namespace satyrr::robot::safety::test {
namespace {

void expect_faulted(const SafetyOutput& out, SafetyReason why) {
  EXPECT_EQ(out.state, SafetyState::kFaulted) << to_string(out.reason);
  EXPECT_EQ(out.reason, why) << to_string(out.reason);
  EXPECT_EQ(out.motor_mode, MotorMode::kDamped) << "faulted means damped, never limp";
  EXPECT_FALSE(out.commands_drive);
  EXPECT_EQ(out.speed_cap_mps, 0.0);
}

TEST_F(SupervisorTest, when_a_motor_is_silent_expect_faulted_motor_silent) {
  to_teleoperated();
  in.devices.motor_silent_mask = 1u << 2;
  tick();
  expect_faulted(out, SafetyReason::kMotorSilent);
  EXPECT_EQ(out.fault_flags, 0u)
      << "a silent motor is its own no-reply bit (device_fault_flags), not the supervisor's";
}

TEST_F(SupervisorTest, when_imu_age_at_threshold_expect_ok_just_above_faulted) {
  to_teleoperated();
  in.devices.imu_age_s = 0.05;
  run_for(0.2);
  EXPECT_EQ(out.state, SafetyState::kTeleoperated);
  in.devices.imu_age_s = 0.0501;
  tick();
  expect_faulted(out, SafetyReason::kImuStale);
  EXPECT_NE(out.fault_flags & kFaultImuStale, 0u);
}

TEST_F(SupervisorTest, when_imu_age_nan_expect_faulted_imu_stale) {
  to_teleoperated();
  in.devices.imu_age_s = std::nan("");
  tick();
  expect_faulted(out, SafetyReason::kImuStale);
}

TEST_F(SupervisorTest, when_no_imu_sample_yet_expect_faulted_not_balancing) {
  in.devices.imu_age_s = std::numeric_limits<double>::infinity();
  tick();
  expect_faulted(out, SafetyReason::kImuStale);
}

TEST_F(SupervisorTest, when_can_bus_off_expect_faulted_can_bus_off_even_with_silent_motors) {
  to_teleoperated();
  in.devices.can_bus_off = true;
  in.devices.motor_silent_mask = 0xF;
  tick();
  expect_faulted(out, SafetyReason::kCanBusOff);
}

TEST_F(SupervisorTest, when_torque_limit_held_at_threshold_expect_ok_just_above_faulted) {
  to_teleoperated();
  in.devices.torque_saturated = true;
  const double t = run_until([&] { return out.state == SafetyState::kFaulted; }, 2.0);
  expect_faulted(out, SafetyReason::kTorqueLimitHeld);
  EXPECT_GT(t, cfg.torque_limit_hold_s);
  EXPECT_LT(t, cfg.torque_limit_hold_s + 0.003);
}

TEST_F(SupervisorTest, when_torque_saturation_intermittent_expect_no_fault) {
  to_teleoperated();
  for (int i = 0; i < 10; ++i) {
    in.devices.torque_saturated = true;
    run_for(0.45);
    in.devices.torque_saturated = false;
    tick();
  }
  EXPECT_EQ(out.state, SafetyState::kTeleoperated);
}

TEST_F(SupervisorTest, when_speed_limit_held_expect_faulted_after_hold_not_before) {
  to_teleoperated();
  in.devices.speed_saturated = true;
  run_for(0.49);
  EXPECT_EQ(out.state, SafetyState::kTeleoperated);
  run_for(0.02);
  expect_faulted(out, SafetyReason::kSpeedLimitHeld);
}

TEST_F(SupervisorTest, when_fault_clears_for_hold_expect_idle_then_balancing_then_arm_needed) {
  to_teleoperated();
  in.devices.motor_silent_mask = 1;
  tick();
  in.devices.motor_silent_mask = 0;
  run_for(0.9);
  EXPECT_EQ(out.state, SafetyState::kFaulted);
  in.devices.motor_silent_mask = 1;  // flicker restarts the hold
  tick();
  in.devices.motor_silent_mask = 0;
  run_for(0.9);
  EXPECT_EQ(out.state, SafetyState::kFaulted);
  run_until([&] { return out.state != SafetyState::kFaulted; }, 0.15);
  EXPECT_EQ(out.state, SafetyState::kIdle);
  EXPECT_EQ(out.reason, SafetyReason::kFaultCleared);
  tick();
  EXPECT_EQ(out.state, SafetyState::kBalancing);
  run_for(0.5);
  EXPECT_EQ(out.state, SafetyState::kBalancing);
}

TEST_F(SupervisorTest, when_fall_detected_expect_fallen_damped_then_idle_after_upright_hold) {
  to_teleoperated();
  in.controller.fallen = true;
  tick();
  EXPECT_EQ(out.state, SafetyState::kFallen);
  EXPECT_EQ(out.reason, SafetyReason::kFallDetected);
  EXPECT_EQ(out.motor_mode, MotorMode::kDamped);
  EXPECT_NE(out.fault_flags & kFaultFallen, 0u);
  in.controller.fallen = false;
  run_for(0.95);
  EXPECT_EQ(out.state, SafetyState::kFallen);
  run_until([&] { return out.state != SafetyState::kFallen; }, 0.1);
  EXPECT_EQ(out.state, SafetyState::kIdle);
  EXPECT_EQ(out.reason, SafetyReason::kFallCleared);
}

TEST_F(SupervisorTest, when_controller_stops_reporting_ready_while_balancing_expect_faulted) {
  to_teleoperated();
  in.controller.ready = false;
  tick();
  expect_faulted(out, SafetyReason::kControllerLost);
}

TEST_F(SupervisorTest, when_fault_during_estop_expect_estopped_and_damped_at_once) {
  to_teleoperated();
  in.controller.measured_forward_speed_mps = 1.0;
  in.estop.hmi_estop = true;
  tick();
  ASSERT_EQ(out.motor_mode, MotorMode::kBalancing);
  in.devices.can_bus_off = true;
  tick();
  EXPECT_EQ(out.state, SafetyState::kEstopped) << "the latch stays the headline";
  EXPECT_EQ(out.motor_mode, MotorMode::kDamped);
}

}  // namespace
}  // namespace satyrr::robot::safety::test
