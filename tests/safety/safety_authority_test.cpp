// Control authority without DDS Security (issue 14): the session bound to the writer that
// armed it (supervisor), OperatorControl sorted per writer (OperatorIntake, the edge), and who
// may reset an HMI e-stop latch (OperatorAuthority, the loop). Lock-step, time given.
#include "safety_fixture.hpp"
#include "satyrr/robot/safety/operator_authority.hpp"
#include "satyrr/robot/safety/operator_intake.hpp"

namespace satyrr::robot::safety::test {
namespace {

WriterId writer(std::uint8_t participant, std::uint8_t entity) {
  WriterId w;
  w.guid[0] = participant;
  w.guid[15] = entity;
  return w;
}
const WriterId kHmiCommands = writer(1, 3);
const WriterId kHmiOperator = writer(1, 4);  // same participant, another writer
const WriterId kIntruder = writer(2, 3);
const WriterId kIntruderOperator = writer(2, 4);

class BindingTest : public SupervisorTest {
 protected:
  void SetUp() override {
    SupervisorTest::SetUp();
    in.command.writer = kHmiCommands;
    to_teleoperated(kSessionA);
  }
};

TEST_F(BindingTest, when_armed_expect_control_bound_to_the_arming_writer) {
  EXPECT_EQ(out.control.session_id, kSessionA);
  EXPECT_TRUE(out.control.writer == kHmiCommands);
  EXPECT_EQ(command_origin(out.control, kSessionA, kIntruder), CommandOrigin::kForeignWriter);
  EXPECT_EQ(command_origin(out.control, kSessionA, kHmiCommands), CommandOrigin::kController);
  EXPECT_EQ(command_origin(out.control, kSessionB, kHmiCommands), CommandOrigin::kForeignSession);
  EXPECT_EQ(command_origin(ControlBinding{}, kSessionB, kIntruder), CommandOrigin::kFree);
}

TEST_F(
    BindingTest,
    when_the_controlling_session_comes_from_another_writer_expect_rejected_counted_never_driving) {
  in.command.setpoint.forward_velocity_mps = 0.3;
  run_for(0.1);
  ASSERT_TRUE(out.commands_drive);
  in.command.writer = kIntruder;
  in.command.setpoint.forward_velocity_mps = 1.0;
  for (int i = 0; i < 50; ++i) {
    tick();
    EXPECT_FALSE(out.commands_drive) << "step " << i;
    EXPECT_EQ(out.command_status, SafetyReason::kForeignSession);
  }
  EXPECT_EQ(out.counters.rejected_foreign_writer, 50U);
  EXPECT_EQ(out.counters.rejected_foreign_commands, 0U) << "a foreign writer is not counted twice";
  // Its commands do not refresh the session: the real HMI went silent, so it safe-stops.
  run_for(0.2);
  EXPECT_EQ(out.state, SafetyState::kSafeStop);
  EXPECT_EQ(out.reason, SafetyReason::kCommandStale);
}

TEST_F(BindingTest, when_the_same_foreign_sample_is_seen_on_several_steps_expect_it_counted_once) {
  stop_stream();
  in.command.writer = kIntruder;
  in.command.age_s = 0.0;
  ++in.command.seq;
  for (int i = 0; i < 5; ++i) tick();
  EXPECT_EQ(out.counters.rejected_foreign_writer, 1U);
}

TEST_F(BindingTest,
       when_the_bound_writer_keeps_streaming_among_foreign_writer_samples_expect_it_keeps_control) {
  in.command.setpoint.forward_velocity_mps = 0.3;
  for (int i = 0; i < 400; ++i) {
    in.command.writer = i % 2 == 0 ? kHmiCommands : kIntruder;
    tick();
  }
  EXPECT_EQ(out.state, SafetyState::kTeleoperated);
  EXPECT_EQ(out.control.session_id, kSessionA);
  EXPECT_EQ(out.counters.rejected_foreign_writer, 200U);
}

TEST_F(BindingTest,
       when_control_is_released_expect_the_binding_cleared_and_a_new_arm_binds_its_own_writer) {
  in.estop.ended_session_id = kSessionA;
  tick();
  in.estop.ended_session_id = 0;
  EXPECT_EQ(out.control.session_id, 0U);
  EXPECT_FALSE(out.control.writer.valid());
  in.command.writer = kIntruder;
  start_stream(kSessionB);
  arm_edge();
  ASSERT_EQ(out.state, SafetyState::kTeleoperated);
  EXPECT_TRUE(out.control.writer == kIntruder);
}

// OperatorIntake (the edge).

ControlBinding controlled_by_a() { return {kSessionA, kHmiCommands}; }
OperatorArrival op(std::uint64_t session, const WriterId& w, bool estop, std::uint32_t resets,
                   bool ended = false, std::int64_t rx = 0) {
  return {session, w, estop, resets, ended, rx};
}

TEST(OperatorIntake, when_the_controlling_participant_writes_expect_its_flags_accepted) {
  OperatorIntake intake;
  const OperatorVerdict v =
      intake.on_arrival(op(kSessionA, kHmiOperator, false, 0, true), controlled_by_a());
  EXPECT_TRUE(v.controller) << "same participant as the command writer, same session";
  EXPECT_FALSE(v.rejected);
}

TEST(OperatorIntake,
     when_another_participant_forges_the_controlling_session_end_expect_rejected_and_counted) {
  OperatorIntake intake;
  const OperatorVerdict v =
      intake.on_arrival(op(kSessionA, kIntruderOperator, false, 0, true), controlled_by_a());
  EXPECT_FALSE(v.controller);
  EXPECT_TRUE(v.rejected);
  EXPECT_EQ(intake.rejected(), 1U);
  // Another session's end is none of the controller's business: not counted.
  EXPECT_FALSE(
      intake.on_arrival(op(kSessionB, kIntruderOperator, false, 0, true), controlled_by_a())
          .rejected);
}

TEST(OperatorIntake, when_anyone_asserts_the_estop_expect_an_assertion) {
  OperatorIntake intake;
  EXPECT_TRUE(intake.on_arrival(op(kSessionB, kIntruderOperator, true, 0), controlled_by_a())
                  .estop_assertion);
  EXPECT_TRUE(
      intake.on_arrival(op(kSessionA, kHmiOperator, true, 0), controlled_by_a()).estop_assertion);
  EXPECT_FALSE(
      intake.on_arrival(op(kSessionA, kHmiOperator, false, 0), controlled_by_a()).estop_assertion);
}

TEST(OperatorIntake, when_a_writer_first_appears_with_any_reset_count_expect_no_reset_request) {
  OperatorIntake intake;
  // A restarted HMI's first sample (its count, whatever an earlier HMI sent) is a baseline.
  EXPECT_FALSE(intake.on_arrival(op(kSessionB, kHmiOperator, false, 7), {}).reset_request);
  EXPECT_FALSE(intake.on_arrival(op(kSessionB, kHmiOperator, false, 7), {}).reset_request);
  EXPECT_TRUE(intake.on_arrival(op(kSessionB, kHmiOperator, false, 8), {}).reset_request);
  // The same writer in a new session (not possible for a real HMI): a baseline again.
  EXPECT_FALSE(intake.on_arrival(op(kSessionA, kHmiOperator, false, 0), {}).reset_request);
}

TEST(OperatorIntake, when_two_writers_interleave_expect_each_reset_count_tracked_on_its_own) {
  OperatorIntake intake;
  EXPECT_FALSE(intake.on_arrival(op(kSessionA, kHmiOperator, false, 1), {}).reset_request);
  EXPECT_FALSE(intake.on_arrival(op(kSessionB, kIntruderOperator, false, 100), {}).reset_request);
  EXPECT_FALSE(intake.on_arrival(op(kSessionA, kHmiOperator, false, 1), {}).reset_request);
  EXPECT_FALSE(intake.on_arrival(op(kSessionB, kIntruderOperator, false, 100), {}).reset_request);
  EXPECT_TRUE(intake.on_arrival(op(kSessionA, kHmiOperator, false, 2), {}).reset_request);
}

TEST(
    OperatorIntake,
    when_more_writers_than_the_table_holds_expect_the_least_recent_forgotten_never_a_reset_invented) {
  OperatorIntake intake;
  for (std::uint8_t i = 0; i < OperatorIntake::kWriters + 1; ++i) {
    EXPECT_FALSE(
        intake.on_arrival(op(100 + i, writer(10 + i, 4), false, 5, false, i), {}).reset_request);
  }
  // The first writer was forgotten: its changed count is a baseline again.
  EXPECT_FALSE(intake.on_arrival(op(100, writer(10, 4), false, 6, false, 50), {}).reset_request);
  // The last one is remembered.
  const std::uint8_t last = OperatorIntake::kWriters;
  EXPECT_TRUE(intake.on_arrival(op(100 + last, writer(10 + last, 4), false, 6, false, 51), {})
                  .reset_request);
}

TEST(LinkStatsAuthority,
     when_controlled_expect_only_the_controlling_participant_else_the_followed_stream) {
  const ControlBinding stream{kSessionA, kHmiCommands};
  EXPECT_TRUE(link_stats_accepted(controlled_by_a(), stream, kSessionA, writer(1, 9)));
  EXPECT_FALSE(link_stats_accepted(controlled_by_a(), stream, kSessionA, writer(2, 9)));
  EXPECT_FALSE(link_stats_accepted(controlled_by_a(), stream, kSessionB, writer(1, 9)));
  EXPECT_TRUE(link_stats_accepted({}, stream, kSessionA, writer(1, 9)))
      << "nobody controls: the followed stream";
  EXPECT_FALSE(link_stats_accepted({}, stream, kSessionA, writer(2, 9)));
  EXPECT_FALSE(link_stats_accepted({}, {}, kSessionA, writer(1, 9)))
      << "no stream followed yet: nobody";
}

// OperatorAuthority (the loop).

class AuthorityTest : public ::testing::Test {
 protected:
  static constexpr std::int64_t kS = 1'000'000'000;
  OperatorNote note(std::uint64_t session, const WriterId& w, bool estop = false,
                    bool ended = false) {
    return {session, w, estop, ended, now};
  }
  void assert_estop(const OperatorNote& n) {
    ++in.assertions;
    in.assertion = n;
  }
  void request_reset(const OperatorNote& n) {
    ++in.resets;
    in.reset = n;
  }
  // One loop step; the supervisor's latch follows the HMI estop / reset as it would.
  void step(std::int64_t dt_ns = 1'200'000) {
    now += dt_ns;
    in.now_mono_ns = now;
    e = EstopInput{};
    a.update(in, e);
    if (e.hmi_estop)
      in.latch.hmi = true;
    else if (e.hmi_reset)
      in.latch.hmi = false;
  }
  std::int64_t now = 10 * kS;
  OperatorAuthority a;
  OperatorAuthorityInput in;
  EstopInput e;
};

TEST_F(AuthorityTest, when_the_latching_session_resets_explicitly_expect_the_reset_passed) {
  assert_estop(note(kSessionA, kHmiOperator, true));
  step();
  EXPECT_TRUE(e.hmi_estop);
  ASSERT_TRUE(a.owner_known());
  EXPECT_EQ(a.owner().session_id, kSessionA);
  step();
  request_reset(note(kSessionA, kHmiOperator));
  step();
  EXPECT_TRUE(e.hmi_reset);
  EXPECT_FALSE(in.latch.hmi);
  EXPECT_EQ(a.refused_resets(), 0U);
}

TEST_F(AuthorityTest,
       when_another_participant_forges_a_reset_of_the_live_latch_expect_refused_and_counted) {
  assert_estop(note(kSessionA, kHmiOperator, true));
  step();
  request_reset(
      note(kSessionA, kIntruderOperator));  // the latching session's id, another participant
  step();
  EXPECT_FALSE(e.hmi_reset);
  request_reset(note(kSessionB, kIntruderOperator));  // its own session
  step();
  EXPECT_FALSE(e.hmi_reset);
  EXPECT_TRUE(in.latch.hmi);
  EXPECT_EQ(a.refused_resets(), 2U);
}

TEST_F(AuthorityTest,
       when_the_latching_hmi_is_gone_and_a_restarted_one_resets_expect_refused_without_security) {
  assert_estop(note(kSessionA, kHmiOperator, true));
  step();
  step(2 * kS);  // the latching HMI fell silent (crashed)
  EXPECT_TRUE(a.owner_gone(now));
  request_reset(note(kSessionB, writer(3, 4)));  // the restarted HMI's explicit reset
  step();
  EXPECT_FALSE(e.hmi_reset) << "without DDS Security only the local reset clears it";
  EXPECT_TRUE(in.latch.hmi);
  EXPECT_EQ(a.refused_resets(), 1U);
}

TEST_F(AuthorityTest,
       when_the_latching_hmi_is_gone_and_hmis_are_authenticated_expect_an_explicit_reset_passed) {
  in.authenticated_hmis = true;
  assert_estop(note(kSessionA, kHmiOperator, true));
  step();
  request_reset(note(kSessionB, writer(3, 4)));
  step();
  EXPECT_FALSE(e.hmi_reset) << "the latching session is alive: only it may reset, security or not";
  step(2 * kS);
  request_reset(note(kSessionB, writer(3, 4)));
  step();
  EXPECT_TRUE(e.hmi_reset);
}

TEST_F(AuthorityTest,
       when_the_owner_keeps_asserting_expect_it_alive_and_its_session_end_makes_it_gone) {
  assert_estop(note(kSessionA, kHmiOperator, true));
  step();
  for (int i = 0; i < 5; ++i) {
    step(kS / 2);
    assert_estop(note(kSessionA, kHmiOperator, true));  // ~2 Hz re-publication
  }
  step();
  EXPECT_FALSE(a.owner_gone(now));
  assert_estop(note(kSessionA, kHmiOperator, true, true));  // its last sample says the session ends
  step();
  EXPECT_TRUE(a.owner_gone(now));
}

// Issue 27 item 1: an owner is taken only on clear -> set; asserting a restored latch used to
// make the asserting writer its owner, and its reset then cleared it.
TEST_F(AuthorityTest, when_the_latch_was_restored_without_an_owner_expect_no_assertion_to_own_it) {
  in.latch.hmi = true;  // restored from the latch file
  step();
  EXPECT_FALSE(a.owner_known());
  request_reset(note(kSessionA, kHmiOperator));
  step();
  EXPECT_FALSE(e.hmi_reset) << "nobody owns a restored latch: local reset only (no security)";
  assert_estop(note(kSessionA, kHmiOperator, true));  // the HMI still says e-stop
  step();
  EXPECT_FALSE(a.owner_known()) << "the latch was already set: no clear -> set, no owner";
  request_reset(note(kSessionA, kHmiOperator));
  step();
  EXPECT_FALSE(e.hmi_reset);
  EXPECT_EQ(a.refused_resets(), 2U);
  in.local_reset = false;
  step();
  in.local_reset = true;
  step();
  EXPECT_TRUE(e.hmi_reset) << "the local reset clears it";
}

TEST_F(AuthorityTest,
       when_a_former_controllers_last_sample_says_estop_expect_no_cause_once_it_lost_control) {
  in.control = {kSessionA, kHmiCommands};
  in.controller_present = true;
  in.controller = note(kSessionA, kHmiOperator, true);
  assert_estop(in.controller);
  step();
  EXPECT_TRUE(e.hmi_estop);
  step();
  EXPECT_TRUE(e.hmi_estop) << "the controller's flag is the cause while it holds control";
  in.control = {};  // its session timed out (the HMI died): its sample stays in the slot
  step(2 * kS);
  EXPECT_FALSE(e.hmi_estop);
  in.local_reset = false;
  step();
  in.local_reset = true;
  step();
  EXPECT_TRUE(e.hmi_reset) << "the local reset of the orphaned latch";
}

TEST_F(AuthorityTest, when_only_the_controller_may_end_expect_its_session_ended_passed) {
  in.control = {kSessionA, kHmiCommands};
  in.controller_present = true;
  in.controller = note(kSessionA, kHmiOperator, false, true);
  step();
  EXPECT_EQ(e.ended_session_id, kSessionA);
  in.controller.session_ended = false;
  step();
  EXPECT_EQ(e.ended_session_id, 0U);
  in.controller.session_ended = true;
  in.control = {kSessionB, kIntruder};  // no longer the controller
  step();
  EXPECT_EQ(e.ended_session_id, 0U);
}

TEST_F(AuthorityTest, when_nothing_is_latched_expect_a_reset_request_ignored_and_not_counted) {
  request_reset(note(kSessionB, kIntruderOperator));
  step();
  EXPECT_FALSE(e.hmi_reset);
  EXPECT_EQ(a.refused_resets(), 0U);
}

// The supervisor with the authority in front of it: a restarted HMI's first sample (whatever
// its reset count) never clears the latch; the local reset still does.
TEST_F(SupervisorTest,
       when_hmi_restarts_while_latched_expect_latched_until_the_local_reset_at_the_robot) {
  OperatorAuthority authority;
  OperatorAuthorityInput ai;
  OperatorIntake intake;
  const auto feed = [&](const OperatorArrival& arr) {
    const OperatorVerdict v = intake.on_arrival(arr, out.control);
    const OperatorNote n{arr.session_id, arr.writer, arr.estop, arr.session_ended, arr.rx_mono_ns};
    if (v.estop_assertion) {
      ++ai.assertions;
      ai.assertion = n;
    }
    if (v.reset_request) {
      ++ai.resets;
      ai.reset = n;
    }
  };
  const auto step_with_authority = [&] {
    ai.now_mono_ns = in.now_mono_ns + kStepNs;
    ai.latch = out.latch;
    ai.control = out.control;
    ai.local_reset = in.estop.local_reset;
    const bool local_estop = in.estop.local_estop, local_reset = in.estop.local_reset;
    authority.update(ai, in.estop);
    in.estop.local_estop = local_estop;
    in.estop.local_reset = local_reset;
    tick();
  };
  tick();
  feed({kSessionA, kHmiOperator, false, 3, false,
        in.now_mono_ns});  // an HMI that reset 3 times before
  feed({kSessionA, kHmiOperator, true, 3, false, in.now_mono_ns});
  step_with_authority();
  ASSERT_EQ(out.state, SafetyState::kEstopped);
  for (int i = 0; i < 2000; ++i) step_with_authority();  // the HMI dies
  // The restarted HMI: its first sample has count 0 (a change from 3 under the old mapping).
  feed({kSessionB, writer(5, 4), false, 0, false, in.now_mono_ns});
  step_with_authority();
  feed({kSessionB, writer(5, 4), false, 1, false, in.now_mono_ns});  // and its operator's reset
  step_with_authority();
  step_with_authority();
  EXPECT_EQ(out.state, SafetyState::kEstopped) << "cleared by a new HMI";
  EXPECT_TRUE(out.latch.hmi);
  EXPECT_EQ(authority.refused_resets(), 1U);
  in.estop.local_reset = false;
  step_with_authority();
  in.estop.local_reset = true;
  step_with_authority();
  EXPECT_FALSE(out.latch.hmi) << "at the robot, the local reset clears a latch whose owner is gone";
  EXPECT_NE(out.state, SafetyState::kEstopped);
}

TEST_F(AuthorityTest, when_the_owner_is_alive_expect_the_local_reset_not_to_clear_its_hmi_latch) {
  assert_estop(note(kSessionA, kHmiOperator, true));
  step();
  in.local_reset = false;
  step();
  in.local_reset = true;
  step();
  EXPECT_FALSE(e.hmi_reset);
  in.local_reset = false;
  step(2 * kS);
  in.local_reset = true;
  step();
  EXPECT_TRUE(e.hmi_reset) << "the owner is gone now";
}

}  // namespace
}  // namespace satyrr::robot::safety::test
