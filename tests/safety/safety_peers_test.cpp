// The supervisor refuses to arm while the only HMIs seen on the hello topic speak another
// protocol major (SafetyInput::peers.no_compatible_hmi), and says so in command_status.
#include "safety_fixture.hpp"

namespace satyrr::robot::safety::test {
namespace {

TEST_F(SupervisorTest,
       when_only_incompatible_hmis_seen_expect_arm_edge_refused_with_no_compatible_hmi) {
  in.peers.no_compatible_hmi = true;
  tick();
  ASSERT_EQ(out.state, SafetyState::kBalancing);
  start_stream(kSessionA);
  arm_edge();
  EXPECT_EQ(out.state, SafetyState::kBalancing);
  EXPECT_EQ(out.reason, SafetyReason::kControllerReady);
  EXPECT_EQ(out.command_status, SafetyReason::kNoCompatibleHmi);
  EXPECT_FALSE(out.commands_drive);
  EXPECT_EQ(out.controller_session_id, 0U);
  run_for(1.0);  // the arm held: still refused
  EXPECT_EQ(out.state, SafetyState::kBalancing);
}

TEST_F(SupervisorTest,
       when_no_command_and_only_incompatible_hmis_seen_expect_status_no_compatible_hmi) {
  in.peers.no_compatible_hmi = true;
  run_for(0.1);
  EXPECT_EQ(out.state, SafetyState::kBalancing);
  EXPECT_EQ(out.command_status, SafetyReason::kNoCompatibleHmi);
  in.peers.no_compatible_hmi = false;
  tick();
  EXPECT_EQ(out.command_status, SafetyReason::kNoCommand);
}

TEST_F(SupervisorTest, when_a_compatible_hmi_appears_expect_a_new_arm_edge_arms) {
  in.peers.no_compatible_hmi = true;
  tick();
  start_stream(kSessionA);
  arm_edge();
  ASSERT_EQ(out.state, SafetyState::kBalancing);
  in.peers.no_compatible_hmi = false;
  tick();  // arm still held: a held arm is no edge
  EXPECT_EQ(out.state, SafetyState::kBalancing);
  EXPECT_EQ(out.command_status, SafetyReason::kNotArmed);
  arm_edge();
  EXPECT_EQ(out.state, SafetyState::kTeleoperated);
  EXPECT_EQ(out.reason, SafetyReason::kArmed);
}

TEST_F(SupervisorTest, when_hold_trigger_and_only_incompatible_hmis_seen_expect_never_armed) {
  cfg.arm.trigger = ArmTrigger::kHold;
  make();
  in.peers.no_compatible_hmi = true;
  tick();
  start_stream(kSessionA);
  in.command.setpoint.arm_request = true;
  run_for(2.0 * cfg.arm.hold_s + 0.1);
  EXPECT_EQ(out.state, SafetyState::kBalancing);
  EXPECT_EQ(out.command_status, SafetyReason::kNoCompatibleHmi);
}

// Already driving (a compatible HMI armed): an incompatible HMI appearing later does not
// stop the robot; the gate is about arming only.
TEST_F(SupervisorTest, when_teleoperated_and_gate_closes_expect_still_driving) {
  to_teleoperated();
  in.peers.no_compatible_hmi = true;
  run_for(0.2);
  EXPECT_EQ(out.state, SafetyState::kTeleoperated);
  EXPECT_TRUE(out.commands_drive);
  EXPECT_EQ(out.command_status, SafetyReason::kNone);
}

}  // namespace
}  // namespace satyrr::robot::safety::test
