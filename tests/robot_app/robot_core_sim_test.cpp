// The robot agent's step (safety supervisor + balance controller) over the simulated plant in
// lock-step: what the running agent does, without DDS. Each test asserts a physical outcome.
#include <gtest/gtest.h>

#include "robot_core_sim_fixture.hpp"

namespace satyrr::robot::testing {
namespace {

constexpr double kDeg = 3.14159265358979 / 180.0;
using safety::SafetyState;

// Stands up, arms with a rising edge of arm_request at zero speed, then drives.
void arm(RobotCoreSim& sim, std::uint64_t session, std::uint32_t& seq) {
  auto idle = velocity_command(session, ++seq, 0.0, false);
  sim.run(0.5, &idle);
  ASSERT_EQ(sim.state(), SafetyState::kBalancing) << safety::to_string(sim.out().safety.reason);
  auto press = velocity_command(session, ++seq, 0.0, true);
  for (int i = 0; i < 20; ++i) {
    press.seq = ++seq;
    sim.step(&press);
  }
  ASSERT_EQ(sim.state(), SafetyState::kTeleoperated) << safety::to_string(sim.out().safety.reason);
}

TEST(RobotCoreSim, when_started_without_commands_expect_balancing_in_place) {
  RobotCoreSim sim;
  sim.run(3.0, nullptr);
  EXPECT_EQ(sim.state(), SafetyState::kBalancing) << safety::to_string(sim.out().safety.reason);
  EXPECT_LT(sim.max_abs_pitch_rad(), 2 * kDeg);
  EXPECT_LT(std::abs(sim.truth().xd_mps), 0.02);
}

TEST(RobotCoreSim, when_armed_and_commanded_1_mps_expect_tracking_balanced) {
  RobotCoreSim sim;
  std::uint32_t seq = 0;
  arm(sim, 7, seq);
  for (int i = 0; i < 833 * 4; ++i) {
    auto c = velocity_command(7, ++seq, 1.0);
    sim.step(&c);
  }
  EXPECT_EQ(sim.state(), SafetyState::kTeleoperated) << safety::to_string(sim.out().safety.reason);
  EXPECT_NEAR(sim.truth().xd_mps, 1.0, 0.05);
  EXPECT_LT(sim.max_abs_pitch_rad(), 15 * kDeg);
}

TEST(RobotCoreSim, when_commands_stop_while_driving_expect_safe_stop_and_standstill_balanced) {
  RobotCoreSim sim;
  std::uint32_t seq = 0;
  arm(sim, 7, seq);
  for (int i = 0; i < 833 * 3; ++i) {
    auto c = velocity_command(7, ++seq, 1.0);
    sim.step(&c);
  }
  ASSERT_GT(sim.truth().xd_mps, 0.9);
  // The stream stops: the last command ages on.
  auto last = velocity_command(7, seq, 1.0);
  const std::int64_t stop_ns = sim.now_ns();
  double safe_stop_after_s = -1.0;
  for (int i = 0; i < 833 * 4; ++i) {
    sim.step(&last, static_cast<double>(sim.now_ns() - stop_ns) * 1e-9);
    if (safe_stop_after_s < 0 && sim.state() == SafetyState::kSafeStop) {
      safe_stop_after_s = static_cast<double>(sim.now_ns() - stop_ns) * 1e-9;
    }
  }
  ASSERT_GT(safe_stop_after_s, 0.0) << "never entered safe-stop";
  EXPECT_LT(safe_stop_after_s, 0.1 + 0.005);
  EXPECT_LT(std::abs(sim.truth().xd_mps), 0.05);
  EXPECT_LT(sim.max_abs_pitch_rad(), 10 * kDeg);
  EXPECT_FALSE(sim.out().safety.motor_mode == safety::MotorMode::kDamped);
}

}  // namespace
}  // namespace satyrr::robot::testing
