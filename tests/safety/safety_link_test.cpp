// Link quality: degrade thresholds, hysteresis and the recovery hold.
#include "safety_fixture.hpp"

namespace satyrr::robot::safety::test {
namespace {

TEST_F(SupervisorTest, when_window_loss_at_threshold_expect_teleoperated_just_above_degraded) {
  to_teleoperated();
  in.link.loss_percent_window = 20.0;
  run_for(0.5);
  EXPECT_EQ(out.state, SafetyState::kTeleoperated);
  in.link.loss_percent_window = 20.1;
  tick();
  EXPECT_EQ(out.state, SafetyState::kDegraded);
  EXPECT_EQ(out.reason, SafetyReason::kLinkLossHigh);
  EXPECT_EQ(out.speed_cap_mps, cfg.degraded_speed_cap_mps);
  EXPECT_TRUE(out.commands_drive) << "degraded still drives, capped";
  EXPECT_FALSE(out.ramp_to_zero);
  EXPECT_EQ(out.motor_mode, MotorMode::kBalancing);
}

// Latency degrades only when the window p99 stays above its threshold for
// degrade_latency_hold_s (one stall lifts the window p99 for less than that).
TEST_F(SupervisorTest, when_p99_latency_at_threshold_expect_teleoperated_just_above_degraded) {
  to_teleoperated();
  in.link.latency_p99_ms = 40.0;
  run_for(cfg.degrade_latency_hold_s + 0.5);
  EXPECT_EQ(out.state, SafetyState::kTeleoperated);
  in.link.latency_p99_ms = 40.1;
  run_for(cfg.degrade_latency_hold_s - 0.01);
  EXPECT_EQ(out.state, SafetyState::kTeleoperated) << "above, but not yet for the hold";
  const double t = run_until([&] { return out.state == SafetyState::kDegraded; }, 0.1);
  EXPECT_EQ(out.state, SafetyState::kDegraded);
  EXPECT_LT(t, 0.02);
  EXPECT_EQ(out.reason, SafetyReason::kLatencyHigh);
}

TEST_F(
    SupervisorTest,
    when_p99_latency_above_threshold_for_less_than_the_hold_expect_teleoperated_and_the_hold_restarts) {
  to_teleoperated();
  in.link.latency_p99_ms = 200.0;
  run_for(cfg.degrade_latency_hold_s - 0.05);
  in.link.latency_p99_ms = 39.9;  // one tick below: the hold restarts
  tick();
  in.link.latency_p99_ms = 200.0;
  run_for(cfg.degrade_latency_hold_s - 0.05);
  EXPECT_EQ(out.state, SafetyState::kTeleoperated);
  in.link.latency_valid = false;  // not measured: no evidence, the hold restarts too
  tick();
  in.link.latency_valid = true;
  run_for(cfg.degrade_latency_hold_s - 0.05);
  EXPECT_EQ(out.state, SafetyState::kTeleoperated);
  run_for(0.1);
  EXPECT_EQ(out.state, SafetyState::kDegraded);
  EXPECT_EQ(out.reason, SafetyReason::kLatencyHigh);
}

TEST_F(SupervisorTest, when_latency_hold_is_zero_expect_degraded_at_the_first_step_above) {
  cfg.degrade_latency_hold_s = 0.0;
  make();
  to_teleoperated();
  in.link.latency_p99_ms = 40.1;
  tick();
  EXPECT_EQ(out.state, SafetyState::kDegraded);
  EXPECT_EQ(out.reason, SafetyReason::kLatencyHigh);
}

TEST_F(SupervisorTest, when_link_metrics_invalid_or_nan_expect_no_degrade) {
  to_teleoperated();
  in.link.loss_valid = false;
  in.link.loss_percent_window = 90.0;
  in.link.latency_valid = false;
  in.link.latency_p99_ms = 500.0;
  run_for(0.5);
  EXPECT_EQ(out.state, SafetyState::kTeleoperated);
  in.link.loss_valid = true;
  in.link.loss_percent_window = std::nan("");
  run_for(0.5);
  EXPECT_EQ(out.state, SafetyState::kTeleoperated);
}

TEST_F(SupervisorTest, when_loss_between_recover_and_degrade_thresholds_expect_stays_degraded) {
  to_teleoperated();
  in.link.loss_percent_window = 25.0;
  tick();
  ASSERT_EQ(out.state, SafetyState::kDegraded);
  in.link.loss_percent_window = 15.0;  // below 20 but not below 10: hysteresis
  run_for(5.0);
  EXPECT_EQ(out.state, SafetyState::kDegraded);
  in.link.loss_percent_window = 10.0;  // not < 10
  run_for(2.0);
  EXPECT_EQ(out.state, SafetyState::kDegraded);
}

TEST_F(SupervisorTest, when_link_good_for_recovery_hold_expect_teleoperated_not_before) {
  to_teleoperated();
  in.link.loss_percent_window = 25.0;
  tick();
  ASSERT_EQ(out.state, SafetyState::kDegraded);
  in.link.loss_percent_window = 9.9;
  in.link.latency_p99_ms = 24.9;
  run_for(0.95);
  EXPECT_EQ(out.state, SafetyState::kDegraded) << "0.95 s < recover_hold_s";
  const double t = run_until([&] { return out.state == SafetyState::kTeleoperated; }, 1.0);
  EXPECT_EQ(out.state, SafetyState::kTeleoperated);
  EXPECT_EQ(out.reason, SafetyReason::kLinkRecovered);
  EXPECT_LT(t, 0.06);
  EXPECT_TRUE(std::isinf(out.speed_cap_mps)) << "the top speed again";
}

TEST_F(SupervisorTest, when_link_relapses_during_recovery_hold_expect_hold_restarts) {
  to_teleoperated();
  in.link.loss_percent_window = 25.0;
  tick();
  in.link.loss_percent_window = 5.0;
  run_for(0.8);
  in.link.loss_percent_window = 15.0;  // not good: the hold restarts
  tick();
  in.link.loss_percent_window = 5.0;
  run_for(0.8);
  EXPECT_EQ(out.state, SafetyState::kDegraded);
  run_for(0.25);
  EXPECT_EQ(out.state, SafetyState::kTeleoperated);
}

TEST_F(SupervisorTest, when_latency_above_recover_threshold_expect_no_recovery) {
  to_teleoperated();
  in.link.latency_p99_ms = 50.0;
  run_until([&] { return out.state == SafetyState::kDegraded; }, cfg.degrade_latency_hold_s + 0.1);
  ASSERT_EQ(out.state, SafetyState::kDegraded);
  in.link.latency_p99_ms = 25.0;  // not < 25
  run_for(3.0);
  EXPECT_EQ(out.state, SafetyState::kDegraded);
}

TEST_F(SupervisorTest, when_loss_not_measured_expect_no_recovery) {
  to_teleoperated();
  in.link.loss_percent_window = 25.0;
  tick();
  in.link.loss_valid = false;
  in.link.loss_percent_window = 0.0;
  run_for(3.0);
  EXPECT_EQ(out.state, SafetyState::kDegraded) << "recovery needs evidence";
}

TEST_F(SupervisorTest, when_armed_on_a_poor_link_expect_degraded_directly) {
  tick();
  in.link.loss_percent_window = 30.0;
  start_stream(kSessionA);
  arm_edge();
  EXPECT_EQ(out.state, SafetyState::kDegraded);
  EXPECT_EQ(out.reason, SafetyReason::kLinkLossHigh);
  EXPECT_EQ(out.controller_session_id, kSessionA);
}

TEST_F(SupervisorTest, when_armed_on_a_link_slow_for_the_hold_expect_degraded_directly_not_before) {
  tick();
  in.link.latency_p99_ms = 60.0;
  start_stream(kSessionA);
  run_for(cfg.degrade_latency_hold_s - 0.1);
  arm_edge();
  EXPECT_EQ(out.state, SafetyState::kTeleoperated) << "slow for less than the hold";
  EXPECT_TRUE(std::isinf(out.speed_cap_mps)) << "the top speed again";
  run_for(0.15);
  EXPECT_EQ(out.state, SafetyState::kDegraded);
  EXPECT_EQ(out.reason, SafetyReason::kLatencyHigh);
}

TEST_F(SupervisorTest, when_degraded_and_command_stale_expect_safe_stop) {
  to_teleoperated();
  in.link.loss_percent_window = 30.0;
  tick();
  ASSERT_EQ(out.state, SafetyState::kDegraded);
  stop_stream();
  run_for(0.15);
  EXPECT_EQ(out.state, SafetyState::kSafeStop);
  EXPECT_EQ(out.reason, SafetyReason::kCommandStale);
}

}  // namespace
}  // namespace satyrr::robot::safety::test
