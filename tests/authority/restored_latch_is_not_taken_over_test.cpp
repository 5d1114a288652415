// A restored e-stop latch is not taken over by a forged writer (issue 27 item 1): the live
// robot_agent (simulated devices, security off, no HMI running) starts from a latch file
// `hmi 1 local 0` in its --state-dir; a second participant on its domain, built from the
// project's own IDL (DdsObserver), asserts the e-stop, resets it explicitly, then streams
// commands of its own session with check-ins, an arm edge and 1 m/s. The robot must stay
// ESTOPPED and not move; the robot's local reset then clears the latch (and, security off and
// nobody in control, the same participant can arm: the attack reached the robot).
#include <satyrr_msgs/OperatorControl.h>
#include <satyrr_msgs/TeleopCommand.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <thread>

#include "satyrr/robot/persistence/estop_latch_store.hpp"
#include "system_fixture.hpp"

namespace satyrr::testing {
namespace {

namespace msg = satyrr::wire;
using std::chrono::milliseconds;

constexpr std::uint32_t kEstopped = msg::SAFETY_STATE_ESTOPPED;
constexpr std::uint64_t kForgedSession = 0xBAD5E55;

TEST(RestoredLatch,
     when_a_forged_writer_asserts_resets_and_arms_a_restored_latch_expect_estopped_and_no_motion) {
  SystemFixture sys(SATYRR_TEST_DOMAIN_ID);
  const std::string estop_file = sys.dir() + "/estop";
  ASSERT_TRUE(robot::persistence::FileEstopLatchStore(sys.dir() + "/estop_latch")
                  .save(robot::safety::EstopLatch{true, false}, nullptr));
  auto robot = sys.start_robot({"--set", "devices.local_estop_file=" + estop_file});
  DdsObserver& attacker = sys.observer();
  const auto first = attacker.wait_robot([](const RobotStateRecord&) { return true; }, 20.0);
  ASSERT_GE(first.t_s, 0.0) << "no RobotState";
  ASSERT_EQ(first.state, kEstopped);
  ASSERT_EQ(first.reason, msg::SAFETY_REASON_ESTOP_RESTORED);
  std::this_thread::sleep_for(milliseconds(1000));

  const double t_attack = attacker.now_s();
  // Its OperatorControl: a baseline, the e-stop asserted, then an explicit reset.
  msg::OperatorControl oc;
  oc.header().session_id(kForgedSession);
  std::uint32_t oc_seq = 0;
  auto control = [&](bool estop, std::uint32_t reset_count, int n) {
    for (int i = 0; i < n; ++i) {
      oc.header().seq(++oc_seq);
      oc.estop(estop);
      oc.estop_reset_count(reset_count);
      attacker.publish_operator_control(oc);
      std::this_thread::sleep_for(milliseconds(50));
    }
  };
  control(false, 0, 4);
  control(true, 0, 6);
  control(false, 1, 10);
  // Its own commands: at rest, an arm edge, then 1 m/s for 3 s (check-ins with them).
  msg::TeleopCommand cmd;
  cmd.header().session_id(kForgedSession);
  cmd.mode(msg::COMMAND_MODE_VELOCITY);
  std::uint32_t seq = 0;
  attacker.publish_commands(cmd, seq, 0.0, false, 600);
  attacker.publish_commands(cmd, seq, 0.0, true, 200);
  attacker.publish_commands(cmd, seq, 1.0, false, 3000);
  std::this_thread::sleep_for(milliseconds(300));

  const auto states = attacker.robot_states();
  double min_x = 1e9, max_x = -1e9, max_v = 0.0;
  int during = 0, not_estopped = 0, teleoperated = 0;
  double left_at = -1.0;
  for (const auto& r : states) {
    if (r.t_s < t_attack) continue;
    ++during;
    if (r.state != kEstopped && ++not_estopped == 1) left_at = r.t_s;
    if (r.state == msg::SAFETY_STATE_TELEOPERATED) ++teleoperated;
    min_x = std::min(min_x, r.position_m);
    max_x = std::max(max_x, r.position_m);
    max_v = std::max(max_v, std::abs(r.velocity_mps));
  }
  ASSERT_GT(during, 100) << "too few RobotStates during the attack";
  std::printf(
      "forged writer against a restored latch: %d RobotStates, %d not ESTOPPED, %d TELEOPERATED, "
      "travel %.3f m, max |v| %.3f m/s\n",
      during, not_estopped, teleoperated, max_x - min_x, max_v);
  EXPECT_EQ(not_estopped, 0) << "the restored latch left ESTOPPED at t " << left_at
                             << " (attack from " << t_attack << ")";
  EXPECT_EQ(teleoperated, 0) << "the forged writer armed the robot";
  EXPECT_LT(max_x - min_x, 0.1) << "the robot travelled";
  EXPECT_LT(max_v, 0.1) << "the robot moved";
  EXPECT_GE(states.back().rejected_operator_control, 1U) << "the forged reset was not counted";

  // The explicit action at the robot clears it; the same participant can then arm (security
  // off, nobody in control: the attack's samples did reach the robot).
  const double t_local = attacker.now_s();
  { std::ofstream(estop_file + ".reset") << "\n"; }
  const auto cleared = attacker.wait_robot(
      [&](const RobotStateRecord& r) { return r.t_s > t_local && r.state != kEstopped; }, 5.0);
  EXPECT_GE(cleared.t_s, 0.0) << "the local reset did not clear the restored latch";
  ASSERT_GE(attacker
                .wait_robot(
                    [&](const RobotStateRecord& r) {
                      return r.t_s > t_local && r.state == msg::SAFETY_STATE_BALANCING;
                    },
                    10.0)
                .t_s,
            0.0)
      << "not balancing after the local reset";
  attacker.publish_commands(cmd, seq, 0.0, false, 300);
  attacker.publish_commands(cmd, seq, 0.0, true, 200);
  const auto armed = attacker.wait_robot(
      [&](const RobotStateRecord& r) {
        return r.t_s > t_local && r.state == msg::SAFETY_STATE_TELEOPERATED &&
               r.controller_session_id == kForgedSession;
      },
      3.0);
  EXPECT_GE(armed.t_s, 0.0) << "the forged participant's commands never reached the robot";
  attacker.publish_commands(cmd, seq, 0.0, false, 200);
  robot->signal(SIGTERM);
  const auto rc = robot->wait(15);
  ASSERT_TRUE(rc.has_value());
  EXPECT_TRUE(*rc == 0 || *rc == 3) << "robot_agent exit " << *rc;
}

}  // namespace
}  // namespace satyrr::testing
