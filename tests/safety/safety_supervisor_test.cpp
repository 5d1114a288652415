// Start-up, arming, command staleness and safe-stop.
#include "safety_fixture.hpp"

namespace satyrr::robot::safety::test {
namespace {

TEST_F(SupervisorTest, at_construction_expect_idle_damped_with_startup_reason) {
  EXPECT_EQ(sup->state(), SafetyState::kIdle);
  EXPECT_EQ(sup->reason(), SafetyReason::kStartup);
  in.controller.ready = false;
  tick();
  EXPECT_EQ(out.state, SafetyState::kIdle);
  EXPECT_EQ(out.motor_mode, MotorMode::kDamped);
  EXPECT_EQ(out.speed_cap_mps, 0.0);
  EXPECT_FALSE(out.commands_drive);
}

TEST_F(SupervisorTest, when_controller_ready_and_standing_still_expect_balancing) {
  tick();
  EXPECT_EQ(out.state, SafetyState::kBalancing);
  EXPECT_EQ(out.reason, SafetyReason::kControllerReady);
  EXPECT_EQ(out.motor_mode, MotorMode::kBalancing);
  EXPECT_TRUE(out.ramp_to_zero);
  EXPECT_EQ(out.speed_cap_mps, 0.0);
  EXPECT_EQ(out.counters.transitions, 1u);
}

TEST_F(SupervisorTest, when_moving_at_standstill_threshold_expect_idle_until_below) {
  in.controller.measured_forward_speed_mps = 0.05;  // not < 0.05
  tick();
  EXPECT_EQ(out.state, SafetyState::kIdle);
  in.controller.measured_forward_speed_mps = 0.049;
  tick();
  EXPECT_EQ(out.state, SafetyState::kBalancing);
}

TEST_F(SupervisorTest, when_fresh_near_zero_command_and_arm_edge_expect_teleoperated) {
  tick();
  start_stream(kSessionA);
  tick();
  EXPECT_EQ(out.state, SafetyState::kBalancing);
  EXPECT_EQ(out.command_status, SafetyReason::kNotArmed);
  EXPECT_FALSE(out.commands_drive);
  arm_edge();
  EXPECT_EQ(out.state, SafetyState::kTeleoperated);
  EXPECT_EQ(out.reason, SafetyReason::kArmed);
  EXPECT_TRUE(out.commands_drive);
  EXPECT_EQ(out.command_status, SafetyReason::kNone);
  EXPECT_TRUE(std::isinf(out.speed_cap_mps)) << "no cap beyond the top speed";
  EXPECT_FALSE(out.ramp_to_zero);
  EXPECT_EQ(out.controller_session_id, kSessionA);
}

TEST_F(SupervisorTest, when_arm_held_from_first_command_of_session_expect_no_arm_until_released) {
  tick();
  start_stream(kSessionA);
  in.command.setpoint.arm_request = true;  // stuck button: never seen released
  run_for(2.0);
  EXPECT_EQ(out.state, SafetyState::kBalancing) << "a held arm is not an explicit arm";
  arm_edge();
  EXPECT_EQ(out.state, SafetyState::kTeleoperated);
}

TEST_F(SupervisorTest, when_arm_command_velocity_at_threshold_expect_refused_below_accepted) {
  tick();
  start_stream(kSessionA);
  in.command.setpoint.forward_velocity_mps = 0.05;  // not < 0.05
  arm_edge();
  EXPECT_EQ(out.state, SafetyState::kBalancing);
  in.command.setpoint.forward_velocity_mps = -0.049;
  arm_edge();
  EXPECT_EQ(out.state, SafetyState::kTeleoperated);
}

TEST_F(SupervisorTest, when_arm_command_yaw_rate_not_near_zero_expect_refused) {
  tick();
  start_stream(kSessionA);
  in.command.setpoint.yaw_rate_radps = 0.1;
  arm_edge();
  EXPECT_EQ(out.state, SafetyState::kBalancing);
  in.command.setpoint.yaw_rate_radps = 0.099;
  arm_edge();
  EXPECT_EQ(out.state, SafetyState::kTeleoperated);
}

TEST_F(SupervisorTest, when_arm_in_acceleration_mode_expect_tilt_must_be_near_zero) {
  tick();
  start_stream(kSessionA);
  in.command.setpoint.mode = TeleopMode::kAcceleration;
  in.command.setpoint.forward_velocity_mps = 0.0;
  in.command.setpoint.tilt_des_rad = 0.02;  // not < 0.02
  arm_edge();
  EXPECT_EQ(out.state, SafetyState::kBalancing);
  in.command.setpoint.tilt_des_rad = 0.019;
  arm_edge();
  EXPECT_EQ(out.state, SafetyState::kTeleoperated);
}

TEST_F(SupervisorTest, when_arm_edge_on_stale_command_expect_refused) {
  tick();
  in.command.present = true;
  in.command.session_id = kSessionA;
  in.command.age_s = 0.101;
  in.command.setpoint.arm_request = false;
  sup->step(in, out);
  in.command.setpoint.arm_request = true;
  in.now_mono_ns += kStepNs;
  sup->step(in, out);
  EXPECT_EQ(out.state, SafetyState::kBalancing);
  EXPECT_EQ(out.command_status, SafetyReason::kCommandStale);
}

TEST_F(SupervisorTest, when_arm_in_idle_expect_refused) {
  in.controller.ready = false;
  start_stream(kSessionA);
  arm_edge();
  EXPECT_EQ(out.state, SafetyState::kIdle);
}

TEST_F(SupervisorTest, when_hold_trigger_expect_arm_only_after_hold_time) {
  cfg.arm.trigger = ArmTrigger::kHold;
  make();
  tick();
  start_stream(kSessionA);
  in.command.setpoint.arm_request = true;
  run_for(0.45);
  EXPECT_EQ(out.state, SafetyState::kBalancing) << "held 0.45 s < 0.5 s";
  run_for(0.06);
  EXPECT_EQ(out.state, SafetyState::kTeleoperated);
  EXPECT_EQ(out.reason, SafetyReason::kArmed);
}

TEST_F(SupervisorTest, when_hold_trigger_released_midway_expect_hold_restarts) {
  cfg.arm.trigger = ArmTrigger::kHold;
  make();
  tick();
  start_stream(kSessionA);
  in.command.setpoint.arm_request = true;
  run_for(0.4);
  in.command.setpoint.arm_request = false;
  tick();
  in.command.setpoint.arm_request = true;
  run_for(0.4);
  EXPECT_EQ(out.state, SafetyState::kBalancing);
}

TEST_F(SupervisorTest,
       when_command_age_just_below_deadline_expect_teleoperated_just_above_safe_stop) {
  to_teleoperated();
  stop_stream();
  const std::int64_t last_rx_ns = in.now_mono_ns - 500'000;  // the last command's arrival
  in.now_mono_ns = last_rx_ns + 99'500'000;
  in.command.age_s = 0.0995;
  sup->step(in, out);
  EXPECT_EQ(out.state, SafetyState::kTeleoperated);
  EXPECT_TRUE(out.commands_drive) << "0.0995 s old is still fresh";
  in.now_mono_ns = last_rx_ns + 100'500'000;
  in.command.age_s = 0.1005;
  sup->step(in, out);
  EXPECT_EQ(out.state, SafetyState::kSafeStop);
  EXPECT_EQ(out.reason, SafetyReason::kCommandStale);
}

TEST_F(SupervisorTest, when_command_stale_expect_safe_stop_within_deadline) {
  to_teleoperated();
  in.command.setpoint.forward_velocity_mps = 1.0;
  in.controller.measured_forward_speed_mps = 1.0;
  run_for(0.1);
  stop_stream();
  const double t = run_until([&] { return out.state == SafetyState::kSafeStop; }, 1.0);
  EXPECT_EQ(out.state, SafetyState::kSafeStop);
  EXPECT_EQ(out.reason, SafetyReason::kCommandStale);
  EXPECT_LE(t, cfg.command_stale_s + 2 * 1.2e-3);
  EXPECT_GT(t, cfg.command_stale_s - 2 * 1.2e-3);
  EXPECT_EQ(out.motor_mode, MotorMode::kBalancing) << "safe-stop keeps balancing";
  EXPECT_TRUE(out.ramp_to_zero);
  EXPECT_EQ(out.ramp_decel_mps2, cfg.safe_stop_decel_mps2);
  EXPECT_EQ(out.ramp_jerk_mps3, cfg.safe_stop_jerk_mps3);
  EXPECT_EQ(out.speed_cap_mps, 0.0);
  EXPECT_FALSE(out.commands_drive);
}

TEST_F(SupervisorTest, when_safe_stopped_and_standing_still_expect_stays_balancing) {
  to_teleoperated();
  stop_stream();
  run_for(0.2);
  ASSERT_EQ(out.state, SafetyState::kSafeStop);
  in.controller.measured_forward_speed_mps = 0.01;
  run_for(5.0);
  EXPECT_EQ(out.state, SafetyState::kSafeStop);
  EXPECT_EQ(out.motor_mode, MotorMode::kBalancing);
  EXPECT_TRUE(out.standstill);
}

TEST_F(SupervisorTest, when_stream_returns_after_safe_stop_expect_explicit_arm_needed) {
  to_teleoperated();
  in.command.setpoint.arm_request = true;  // operator keeps the arm button pressed throughout
  tick();
  stop_stream();
  run_for(0.2);
  ASSERT_EQ(out.state, SafetyState::kSafeStop);
  start_stream(kSessionA);
  in.command.setpoint.arm_request = true;
  run_for(1.0);
  EXPECT_EQ(out.state, SafetyState::kSafeStop) << "fresh stream alone must not resume";
  arm_edge();
  EXPECT_EQ(out.state, SafetyState::kTeleoperated);
  EXPECT_EQ(out.reason, SafetyReason::kArmed);
}

TEST_F(SupervisorTest, when_robot_still_moving_in_safe_stop_expect_arm_refused) {
  to_teleoperated();
  stop_stream();
  run_for(0.2);
  in.controller.measured_forward_speed_mps = 0.3;
  start_stream(kSessionA);
  arm_edge();
  EXPECT_EQ(out.state, SafetyState::kSafeStop);
  in.controller.measured_forward_speed_mps = 0.0;
  arm_edge();
  EXPECT_EQ(out.state, SafetyState::kTeleoperated);
}

TEST_F(SupervisorTest, when_restarted_hmi_sends_arm_edge_expect_new_session_controls) {
  to_teleoperated(kSessionA);
  stop_stream();  // HMI killed
  run_for(1.2);   // past the session timeout
  EXPECT_EQ(out.state, SafetyState::kSafeStop);
  EXPECT_EQ(out.controller_session_id, 0u);
  start_stream(kSessionB);  // restarted HMI: a new session id
  run_for(0.1);
  EXPECT_EQ(out.state, SafetyState::kSafeStop);
  arm_edge();
  EXPECT_EQ(out.state, SafetyState::kTeleoperated);
  EXPECT_EQ(out.controller_session_id, kSessionB);
}

TEST(SafetyReasonText, every_reason_and_state_has_a_name) {
  for (std::uint32_t r = 0; r <= static_cast<std::uint32_t>(SafetyReason::kNotEnabled); ++r)
    EXPECT_STRNE(to_string(static_cast<SafetyReason>(r)), "unknown") << r;
  for (int s = 0; s <= 7; ++s) EXPECT_STRNE(to_string(static_cast<SafetyState>(s)), "UNKNOWN") << s;
  EXPECT_STREQ(to_string(MotorMode::kDamped), "damped");
}

}  // namespace
}  // namespace satyrr::robot::safety::test
