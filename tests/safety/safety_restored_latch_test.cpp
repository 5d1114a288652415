// A latch whose owner is unknown (restored from the latch file, or a corrupt store: issue 27
// item 1): no later e-stop assertion makes its writer the owner, so without DDS Security only
// the robot's local reset clears it; with authenticated HMIs, any HMI identity's explicit reset
// (SAFETY.md "Control authority"). The supervisor with the loop's OperatorAuthority and the
// edge's OperatorIntake in front of it, lock-step, time given.
#include <cstdint>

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
constexpr std::uint64_t kIntruderSession = 0xBAD5E55;
const WriterId kIntruderCommands = writer(7, 3);
const WriterId kIntruderOperator = writer(7, 4);
const WriterId kHmiOperator = writer(1, 4);

// The chain of the robot: OperatorIntake (edge) -> OperatorAuthority (loop) -> supervisor.
class RestoredLatchTest : public SupervisorTest {
 protected:
  void start_latched(EstopLatch restored, bool corrupt = false) {
    make(restored, corrupt);
    step();
    ASSERT_EQ(out.state, SafetyState::kEstopped) << to_string(out.reason);
  }
  // An OperatorControl sample arriving now (as the edge sorts it).
  void arrive(std::uint64_t session_id, const WriterId& w, bool estop, std::uint32_t reset_count) {
    const OperatorArrival a{session_id, w, estop, reset_count, false, in.now_mono_ns};
    const OperatorVerdict v = intake.on_arrival(a, out.control);
    const OperatorNote n{a.session_id, a.writer, a.estop, a.session_ended, a.rx_mono_ns};
    if (v.estop_assertion) {
      ++ai.assertions;
      ai.assertion = n;
    }
    if (v.reset_request) {
      ++ai.resets;
      ai.reset = n;
    }
  }
  // One loop step: the authority fills the HMI part of the e-stop input, then the supervisor.
  void step() {
    ai.now_mono_ns = in.now_mono_ns + kStepNs;
    ai.latch = out.latch;
    ai.control = out.control;
    ai.local_reset = local_reset;
    authority.update(ai, in.estop);
    in.estop.local_estop = false;
    in.estop.local_reset = local_reset;
    tick();
    if (out.commands_drive) ++driving_steps;
    if (out.state != SafetyState::kEstopped) ++unlatched_steps;
  }
  void steps_for(double s) {
    const auto n = static_cast<int>(s / (static_cast<double>(kStepNs) * 1e-9) + 0.5);
    for (int i = 0; i < n; ++i) step();
  }
  // The local reset at the robot: released, then pressed (an edge), then released.
  void local_reset_press() {
    local_reset = false;
    step();
    local_reset = true;
    step();
    local_reset = false;
    step();
  }
  // What an intruder (security off, no HMI running) did on the bench: its OperatorControl
  // (baseline, assertion, explicit reset), then a command stream of its own with check-ins,
  // an arm edge and 1 m/s for 2 s.
  void intruder_asserts_resets_arms_and_drives() {
    arrive(kIntruderSession, kIntruderOperator, false, 0);  // its first sample: the baseline
    step();
    arrive(kIntruderSession, kIntruderOperator, true, 0);  // asserts the e-stop
    steps_for(0.1);
    arrive(kIntruderSession, kIntruderOperator, false, 1);  // and resets it explicitly
    steps_for(0.5);
    in.command.writer = kIntruderCommands;
    start_stream(kIntruderSession);
    steps_for(0.3);
    in.command.setpoint.arm_request = true;
    steps_for(0.1);
    in.command.setpoint.arm_request = false;
    in.command.setpoint.forward_velocity_mps = 1.0;
    steps_for(2.0);
  }

  OperatorIntake intake;
  OperatorAuthority authority;
  OperatorAuthorityInput ai;
  bool local_reset = false;
  int driving_steps = 0;
  int unlatched_steps = 0;
};

TEST_F(
    RestoredLatchTest,
    when_a_restored_latch_is_asserted_and_reset_by_a_new_writer_expect_latched_without_security) {
  start_latched(EstopLatch{true, false});  // the latch file says `hmi 1 local 0`
  EXPECT_EQ(out.reason, SafetyReason::kEstopRestored);
  intruder_asserts_resets_arms_and_drives();
  EXPECT_EQ(out.state, SafetyState::kEstopped) << to_string(out.reason);
  EXPECT_TRUE(out.latch.hmi);
  EXPECT_EQ(unlatched_steps, 0) << "the restored latch was cleared by a writer's own reset";
  EXPECT_EQ(driving_steps, 0) << "the intruder drove";
  EXPECT_FALSE(authority.owner_known()) << "an assertion of a latch already set took its owner";
  EXPECT_EQ(authority.refused_resets(), 1U);
}

TEST_F(RestoredLatchTest,
       when_a_corrupt_store_latched_both_and_a_new_writer_resets_expect_the_hmi_latch_held) {
  start_latched(EstopLatch{true, true}, true);
  EXPECT_EQ(out.reason, SafetyReason::kLatchStoreCorrupt);
  intruder_asserts_resets_arms_and_drives();
  EXPECT_TRUE(out.latch.hmi);
  EXPECT_EQ(unlatched_steps, 0);
  EXPECT_EQ(driving_steps, 0);
  local_reset_press();
  EXPECT_FALSE(out.latch.hmi) << "the local reset clears the orphaned HMI latch too";
  EXPECT_FALSE(out.latch.local);
}

TEST_F(RestoredLatchTest, when_a_restored_latch_is_reset_locally_expect_cleared_even_if_asserted) {
  start_latched(EstopLatch{true, false});
  arrive(kIntruderSession, kIntruderOperator, false, 0);
  step();
  arrive(kIntruderSession, kIntruderOperator, true, 0);  // asserted again: still nobody's
  steps_for(0.1);
  arrive(kIntruderSession, kIntruderOperator, false, 0);  // the cause gone
  steps_for(0.1);
  local_reset_press();
  EXPECT_FALSE(out.latch.hmi);
  EXPECT_NE(out.state, SafetyState::kEstopped) << to_string(out.reason);
}

TEST_F(RestoredLatchTest,
       when_the_local_reset_cleared_a_restored_latch_expect_the_next_assertion_to_own_its_latch) {
  start_latched(EstopLatch{true, false});
  local_reset_press();
  ASSERT_FALSE(out.latch.hmi);
  arrive(kSessionA, kHmiOperator, false, 0);
  step();
  arrive(kSessionA, kHmiOperator, true, 0);  // clear -> set: its latch
  step();
  ASSERT_TRUE(out.latch.hmi);
  ASSERT_TRUE(authority.owner_known());
  EXPECT_EQ(authority.owner().session_id, kSessionA);
  arrive(kSessionA, kHmiOperator, false, 1);
  steps_for(0.1);
  EXPECT_FALSE(out.latch.hmi) << "the owner's explicit reset";
}

TEST_F(RestoredLatchTest, when_hmis_are_authenticated_expect_an_hmis_explicit_reset_to_clear_it) {
  ai.authenticated_hmis = true;
  start_latched(EstopLatch{true, false});
  arrive(kSessionA, kHmiOperator, false, 0);  // an HMI identity's baseline
  step();
  arrive(kSessionA, kHmiOperator, false, 1);  // its explicit reset
  steps_for(0.1);
  EXPECT_FALSE(out.latch.hmi)
      << "with DDS Security any HMI identity resets a latch whose owner is gone";
  EXPECT_EQ(authority.refused_resets(), 0U);
}

TEST_F(RestoredLatchTest,
       when_hmis_are_authenticated_and_one_asserts_first_expect_its_explicit_reset_to_clear_it) {
  ai.authenticated_hmis = true;
  start_latched(EstopLatch{true, false});
  arrive(kSessionA, kHmiOperator, false, 0);
  step();
  arrive(kSessionA, kHmiOperator, true, 0);
  steps_for(0.1);
  EXPECT_FALSE(authority.owner_known());
  arrive(kSessionA, kHmiOperator, false, 1);
  steps_for(0.1);
  EXPECT_FALSE(out.latch.hmi);
}

TEST_F(RestoredLatchTest,
       when_a_restored_latch_has_no_owner_expect_a_reset_request_refused_and_counted) {
  start_latched(EstopLatch{true, false});
  arrive(kSessionA, kHmiOperator, false, 0);
  step();
  arrive(kSessionA, kHmiOperator, false, 1);
  steps_for(0.1);
  EXPECT_TRUE(out.latch.hmi);
  EXPECT_EQ(authority.refused_resets(), 1U);
}

}  // namespace
}  // namespace satyrr::robot::safety::test
