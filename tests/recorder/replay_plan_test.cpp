// What replay plays (pure): one session's commands from the moment the recorded robot was
// ready, offsets in seconds, its OperatorControl samples, the recorded distance; fresh headers.
#include "satyrr/recorder/replay_plan.hpp"

#include <gtest/gtest.h>

namespace {

using namespace satyrr::recorder;
namespace w = satyrr::wire;

Timed<w::TeleopCommand> cmd(std::int64_t t_ns, std::uint64_t session, double v) {
  Timed<w::TeleopCommand> c;
  c.t_ns = t_ns;
  c.sample.header().session_id(session);
  c.sample.forward_velocity_mps(v);
  return c;
}

Timed<w::RobotState> state(std::int64_t t_ns, std::uint32_t s, double x) {
  Timed<w::RobotState> r;
  r.t_ns = t_ns;
  r.sample.safety_state(s);
  r.sample.balance_valid(true);
  r.sample.position_m(x);
  return r;
}

TEST(ReplayPlan, when_commands_precede_the_ready_robot_expect_them_skipped_and_offsets_from_ready) {
  const std::vector<Timed<w::TeleopCommand>> c = {
      cmd(1'000'000'000, 7, 0.0), cmd(2'000'000'000, 7, 0.1), cmd(2'500'000'000, 9, 5.0),
      cmd(3'500'000'000, 7, 0.5)};
  std::vector<Timed<w::OperatorControl>> o(1);
  o[0].t_ns = 1'500'000'000;
  o[0].sample.header().session_id(7);
  const std::vector<Timed<w::RobotState>> s = {
      state(1'200'000'000, w::SAFETY_STATE_IDLE, 0.0),
      state(1'800'000'000, w::SAFETY_STATE_BALANCING, 0.01),
      state(4'000'000'000, w::SAFETY_STATE_TELEOPERATED, 4.01)};
  ReplayPlan p;
  std::string error;
  ASSERT_TRUE(make_replay_plan(c, o, s, std::nullopt, p, error)) << error;
  EXPECT_EQ(p.recorded_session_id, 7U);
  ASSERT_EQ(p.commands.size(), 2U)
      << "the command before the robot was ready and the other session's are left out";
  EXPECT_NEAR(p.command_offsets_s[0], 0.2, 1e-9);
  EXPECT_NEAR(p.command_offsets_s[1], 1.7, 1e-9);
  EXPECT_DOUBLE_EQ(p.commands[1].forward_velocity_mps(), 0.5);
  ASSERT_EQ(p.operator_controls.size(), 1U);
  EXPECT_DOUBLE_EQ(p.operator_offsets_s[0], 0.0)
      << "an OperatorControl sent before the start goes first";
  EXPECT_TRUE(p.has_distance);
  EXPECT_NEAR(p.recorded_distance_m, 4.0, 1e-9);
}

TEST(ReplayPlan, when_no_robot_state_was_ever_ready_expect_a_refusal_saying_why) {
  ReplayPlan p;
  std::string error;
  EXPECT_FALSE(make_replay_plan({cmd(1, 7, 0.0)}, {}, {state(1, w::SAFETY_STATE_IDLE, 0.0)},
                                std::nullopt, p, error));
  EXPECT_NE(error.find("ready"), std::string::npos) << error;
  EXPECT_FALSE(make_replay_plan({}, {}, {}, std::nullopt, p, error));
  EXPECT_NE(error.find("no TeleopCommand"), std::string::npos) << error;
}

TEST(ReplayPlan, when_restamped_expect_the_new_session_seq_and_stamps) {
  w::StreamHeader h;
  h.session_id(1);
  h.seq(99);
  restamp(h, 42, 1, 123);
  EXPECT_EQ(h.session_id(), 42U);
  EXPECT_EQ(h.seq(), 1U);
  EXPECT_EQ(h.sample_stamp_realtime_ns(), 123);
  EXPECT_EQ(h.send_stamp_realtime_ns(), 123);
}

}  // namespace
