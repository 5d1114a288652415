// Exclusive control by one HMI session.
#include "safety_fixture.hpp"

namespace satyrr::robot::safety::test {
namespace {

TEST_F(SupervisorTest, when_second_session_sends_while_first_controls_expect_rejected_and_counted) {
  to_teleoperated(kSessionA);
  const auto before = out.counters.rejected_foreign_commands;
  session = kSessionB;  // B's commands now fill the slot
  in.command.setpoint.arm_request = false;
  for (int i = 0; i < 10; ++i) tick();
  EXPECT_EQ(out.counters.rejected_foreign_commands, before + 10);
  EXPECT_FALSE(out.commands_drive);
  EXPECT_EQ(out.command_status, SafetyReason::kForeignSession);
  EXPECT_EQ(out.controller_session_id, kSessionA);
  // The same foreign sample seen on two steps is counted once.
  streaming = false;
  tick();
  tick();
  EXPECT_EQ(out.counters.rejected_foreign_commands, before + 10);
}

TEST_F(SupervisorTest, when_second_session_arms_while_first_holds_control_expect_refused) {
  to_teleoperated(kSessionA);
  stop_stream();
  run_for(0.2);  // A silent: safe-stop, but A still holds control
  ASSERT_EQ(out.state, SafetyState::kSafeStop);
  start_stream(kSessionB);
  arm_edge();
  EXPECT_EQ(out.state, SafetyState::kSafeStop);
  EXPECT_EQ(out.controller_session_id, kSessionA);
}

TEST_F(SupervisorTest,
       when_first_session_silent_just_below_timeout_expect_control_kept_above_released) {
  to_teleoperated(kSessionA);
  const std::int64_t last_rx_ns = in.now_mono_ns - 500'000;
  stop_stream();
  in.command.session_id = kSessionB;
  in.command.age_s = 0.0005;
  in.now_mono_ns = last_rx_ns + 999'000'000;
  sup->step(in, out);
  EXPECT_EQ(out.controller_session_id, kSessionA);
  EXPECT_EQ(out.command_status, SafetyReason::kForeignSession);
  in.now_mono_ns = last_rx_ns + 1'001'000'000;
  in.op.checkin_session_id = kSessionB;  // B is a live HMI: checked in
  in.op.checkin_rx_mono_ns = in.now_mono_ns;
  sup->step(in, out);
  EXPECT_EQ(out.controller_session_id, 0u);
  EXPECT_EQ(out.state, SafetyState::kSafeStop);
  EXPECT_EQ(out.command_status, SafetyReason::kNotArmed);
}

TEST_F(SupervisorTest, when_first_session_times_out_expect_second_accepted_after_arm) {
  to_teleoperated(kSessionA);
  stop_stream();
  run_for(1.05);
  EXPECT_EQ(out.controller_session_id, 0u);
  start_stream(kSessionB);
  arm_edge();
  EXPECT_EQ(out.state, SafetyState::kTeleoperated);
  EXPECT_EQ(out.controller_session_id, kSessionB);
  EXPECT_TRUE(out.commands_drive);
}

TEST_F(SupervisorTest, when_first_session_ends_expect_safe_stop_and_second_accepted) {
  to_teleoperated(kSessionA);
  in.estop.ended_session_id = kSessionA;
  tick();
  EXPECT_EQ(out.state, SafetyState::kSafeStop);
  EXPECT_EQ(out.reason, SafetyReason::kSessionEnded);
  EXPECT_EQ(out.controller_session_id, 0u);
  in.estop.ended_session_id = 0;
  start_stream(kSessionB);
  arm_edge();
  EXPECT_EQ(out.state, SafetyState::kTeleoperated);
  EXPECT_EQ(out.controller_session_id, kSessionB);
}

TEST_F(SupervisorTest, when_other_session_announces_end_expect_control_unchanged) {
  to_teleoperated(kSessionA);
  in.estop.ended_session_id = kSessionB;
  run_for(0.1);
  EXPECT_EQ(out.state, SafetyState::kTeleoperated);
  EXPECT_EQ(out.controller_session_id, kSessionA);
}

TEST_F(SupervisorTest, when_foreign_commands_interleave_expect_controller_stream_still_drives) {
  to_teleoperated(kSessionA);
  for (int i = 0; i < 100; ++i) {
    session = (i % 2 == 0) ? kSessionB : kSessionA;
    tick();
    EXPECT_EQ(out.commands_drive, session == kSessionA);
  }
  EXPECT_EQ(out.state, SafetyState::kTeleoperated);
}

}  // namespace
}  // namespace satyrr::robot::safety::test
