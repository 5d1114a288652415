// E-stop: latching, controlled stop then damping, reset rules, restored latch.
#include "safety_fixture.hpp"

namespace satyrr::robot::safety::test {
namespace {

TEST_F(SupervisorTest, when_hmi_estop_while_driving_expect_controlled_stop_then_damped) {
  to_teleoperated();
  in.controller.measured_forward_speed_mps = 1.0;
  in.estop.hmi_estop = true;
  tick();
  EXPECT_EQ(out.state, SafetyState::kEstopped);
  EXPECT_EQ(out.reason, SafetyReason::kEstopHmi);
  EXPECT_EQ(out.motor_mode, MotorMode::kBalancing) << "controlled stop first";
  EXPECT_TRUE(out.ramp_to_zero);
  EXPECT_EQ(out.ramp_decel_mps2, cfg.estop_decel_mps2);
  EXPECT_FALSE(out.commands_drive);
  EXPECT_TRUE(out.latch.hmi);
  EXPECT_TRUE(out.latch_changed);
  in.estop.hmi_estop = false;  // the HMI's flag drops: the latch holds
  run_for(0.3);
  EXPECT_EQ(out.motor_mode, MotorMode::kBalancing);
  EXPECT_FALSE(out.latch_changed);
  EXPECT_FALSE(out.lower_body) << "lowering waits for the stop";
  in.controller.measured_forward_speed_mps = 0.04;
  tick();
  EXPECT_EQ(out.state, SafetyState::kEstopped);
  EXPECT_EQ(out.motor_mode, MotorMode::kBalancing) << "stopped: settle (lower) before the cut";
  EXPECT_TRUE(out.lower_body);
  run_for(0.5);
  EXPECT_EQ(out.motor_mode, MotorMode::kBalancing);
  EXPECT_TRUE(out.lower_body);
  in.controller.height_settled = true;
  tick();
  EXPECT_EQ(out.motor_mode, MotorMode::kDamped) << "damped once lowered";
  EXPECT_FALSE(out.lower_body);
  in.controller.measured_forward_speed_mps = 0.3;
  in.controller.height_settled = false;
  tick();
  EXPECT_EQ(out.motor_mode, MotorMode::kDamped) << "never back to balancing once damped";
}

TEST_F(SupervisorTest, when_device_fault_during_settle_expect_damped_at_once) {
  to_teleoperated();
  in.estop.local_estop = true;
  in.controller.measured_forward_speed_mps = 0.0;
  tick();
  tick();
  ASSERT_TRUE(out.lower_body);
  ASSERT_EQ(out.motor_mode, MotorMode::kBalancing);
  in.devices.can_bus_off = true;
  tick();
  EXPECT_EQ(out.motor_mode, MotorMode::kDamped);
  EXPECT_EQ(out.state, SafetyState::kEstopped);
}

TEST_F(SupervisorTest, when_shutdown_requested_expect_settle_then_cut_without_a_latch) {
  to_teleoperated();
  in.controller.measured_forward_speed_mps = 1.0;
  const std::uint64_t version = out.latch_version;
  in.estop.shutdown = true;
  tick();
  EXPECT_EQ(out.state, SafetyState::kEstopped);
  EXPECT_EQ(out.reason, SafetyReason::kEstopLocal);
  EXPECT_EQ(out.motor_mode, MotorMode::kBalancing) << "controlled stop first";
  EXPECT_EQ(out.ramp_decel_mps2, cfg.estop_decel_mps2);
  EXPECT_FALSE(out.latch.latched()) << "nothing to persist: the next start is not e-stopped";
  EXPECT_EQ(out.latch_version, version);
  in.controller.measured_forward_speed_mps = 0.0;
  tick();
  EXPECT_TRUE(out.lower_body);
  in.controller.height_settled = true;
  tick();
  EXPECT_EQ(out.motor_mode, MotorMode::kDamped);
}

TEST_F(SupervisorTest, when_settle_then_cut_does_not_converge_expect_damped_after_max_stop_time) {
  to_teleoperated();
  in.controller.measured_forward_speed_mps = 1.0;
  in.estop.local_estop = true;
  tick();
  EXPECT_EQ(out.reason, SafetyReason::kEstopLocal);
  run_for(cfg.estop_max_stop_s - 0.01);
  EXPECT_EQ(out.motor_mode, MotorMode::kBalancing);
  run_for(0.02);
  EXPECT_EQ(out.motor_mode, MotorMode::kDamped);
}

TEST_F(SupervisorTest, when_estop_from_idle_expect_damped_at_once) {
  in.controller.ready = false;
  in.estop.local_estop = true;
  tick();
  EXPECT_EQ(out.state, SafetyState::kEstopped);
  EXPECT_EQ(out.motor_mode, MotorMode::kDamped);
}

TEST_F(SupervisorTest, when_hmi_reset_while_hmi_estop_persists_expect_refused_and_counted) {
  to_teleoperated();
  in.estop.hmi_estop = true;
  tick();
  in.estop.hmi_reset = true;
  tick();
  EXPECT_EQ(out.state, SafetyState::kEstopped);
  EXPECT_TRUE(out.latch.hmi);
  EXPECT_EQ(out.counters.refused_estop_resets, 1u);
  // Cause removed while reset is still held: a held reset does not act.
  in.estop.hmi_estop = false;
  run_for(0.1);
  EXPECT_TRUE(out.latch.hmi);
  // A fresh reset edge after the cause is gone resets.
  in.estop.hmi_reset = false;
  tick();
  in.estop.hmi_reset = true;
  tick();
  EXPECT_FALSE(out.latch.hmi);
  EXPECT_TRUE(out.latch_changed);
  EXPECT_NE(out.state, SafetyState::kEstopped);
  EXPECT_EQ(out.reason, SafetyReason::kEstopReset);
}

TEST_F(SupervisorTest, when_local_reset_on_hmi_latch_expect_refused_and_vice_versa) {
  tick();
  in.estop.hmi_estop = true;
  tick();
  in.estop.hmi_estop = false;
  in.estop.local_reset = true;
  tick();
  EXPECT_TRUE(out.latch.hmi) << "local reset must not clear an HMI e-stop";
  in.estop.local_reset = false;
  in.estop.local_estop = true;
  tick();
  in.estop.local_estop = false;
  tick();
  in.estop.hmi_reset = true;
  tick();
  EXPECT_FALSE(out.latch.hmi);
  EXPECT_TRUE(out.latch.local) << "HMI reset must not clear a local e-stop";
  EXPECT_EQ(out.state, SafetyState::kEstopped) << "one latch is still set";
  in.estop.local_reset = true;
  tick();
  EXPECT_FALSE(out.latch.latched());
  EXPECT_EQ(out.reason, SafetyReason::kEstopReset);
}

TEST_F(SupervisorTest, when_local_reset_while_local_estop_held_expect_refused) {
  tick();
  in.estop.local_estop = true;
  tick();
  in.estop.local_reset = true;
  run_for(0.5);
  EXPECT_TRUE(out.latch.local);
  EXPECT_EQ(out.counters.refused_estop_resets, 1u) << "one edge, one refusal";
}

TEST_F(SupervisorTest, when_reset_after_damped_stop_expect_idle_then_arm_needed) {
  to_teleoperated();
  in.estop.hmi_estop = true;
  tick();  // standing still: lowering at once, damped once settled low
  ASSERT_TRUE(out.lower_body);
  in.controller.height_settled = true;
  tick();
  ASSERT_EQ(out.motor_mode, MotorMode::kDamped);
  in.controller.height_settled = false;
  in.estop.hmi_estop = false;
  in.estop.hmi_reset = true;
  tick();
  EXPECT_EQ(out.state, SafetyState::kIdle);
  EXPECT_EQ(out.reason, SafetyReason::kEstopReset);
  EXPECT_EQ(out.motor_mode, MotorMode::kDamped);
  tick();
  EXPECT_EQ(out.state, SafetyState::kBalancing);
  run_for(0.5);
  EXPECT_EQ(out.state, SafetyState::kBalancing) << "no resume without an arm";
  arm_edge();
  EXPECT_EQ(out.state, SafetyState::kTeleoperated);
}

TEST_F(SupervisorTest, when_reset_during_controlled_stop_expect_balancing_not_damped) {
  to_teleoperated();
  in.controller.measured_forward_speed_mps = 0.8;
  in.estop.hmi_estop = true;
  tick();
  in.estop.hmi_estop = false;
  in.estop.hmi_reset = true;
  tick();
  EXPECT_EQ(out.state, SafetyState::kBalancing);
  EXPECT_EQ(out.motor_mode, MotorMode::kBalancing);
  EXPECT_TRUE(out.ramp_to_zero);
}

TEST_F(SupervisorTest, when_latch_changes_expect_version_increments_once_per_change) {
  tick();
  const auto v0 = out.latch_version;
  in.estop.local_estop = true;
  run_for(0.1);
  EXPECT_EQ(out.latch_version, v0 + 1);
  in.estop.local_estop = false;
  in.estop.local_reset = true;
  tick();
  EXPECT_EQ(out.latch_version, v0 + 2);
}

TEST_F(SupervisorTest, when_restored_latched_expect_estopped_damped_until_reset) {
  make(EstopLatch{true, false});
  EXPECT_EQ(sup->state(), SafetyState::kEstopped);
  in.estop.hmi_reset = true;  // held since start: not an edge
  tick();
  EXPECT_EQ(out.state, SafetyState::kEstopped);
  EXPECT_EQ(out.reason, SafetyReason::kEstopRestored);
  EXPECT_EQ(out.motor_mode, MotorMode::kDamped);
  EXPECT_FALSE(out.latch_changed);
  run_for(0.1);
  EXPECT_EQ(out.state, SafetyState::kEstopped);
  in.estop.hmi_reset = false;
  tick();
  in.estop.hmi_reset = true;
  tick();
  EXPECT_EQ(out.state, SafetyState::kIdle);
  EXPECT_EQ(out.reason, SafetyReason::kEstopReset);
}

TEST_F(SupervisorTest, when_latch_store_corrupt_expect_latched_by_both_with_reason) {
  make({}, true);
  tick();
  EXPECT_EQ(out.state, SafetyState::kEstopped);
  EXPECT_EQ(out.reason, SafetyReason::kLatchStoreCorrupt);
  EXPECT_TRUE(out.latch.hmi);
  EXPECT_TRUE(out.latch.local);
  EXPECT_TRUE(out.latch_changed) << "the store gets rewritten with a valid latch";
  EXPECT_EQ(out.motor_mode, MotorMode::kDamped);
}

}  // namespace
}  // namespace satyrr::robot::safety::test
