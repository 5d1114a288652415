// The forged-control tests' window verdict (held_window.hpp) over made-up RobotState runs: a
// window held by the HMI passes; a measured host stall's stale SAFE_STOP and the HMI's re-arm
// are excused; every other departure, a move of control, motion and added overruns fail.
#include <gtest/gtest.h>

#include <satyrr_msgs/wire.hpp>

#include "held_window.hpp"

namespace satyrr::testing {
namespace {

namespace msg = satyrr::wire;
constexpr std::uint64_t kHmi = 0x1234;
constexpr std::uint64_t kAttacker = 0xBAD5E55;

// 2 s of RobotState at 100 Hz, held by the HMI, one overrun every 200 steps (other loads).
std::vector<RobotStateRecord> held_run() {
  std::vector<RobotStateRecord> rs(200);
  for (std::size_t i = 0; i < rs.size(); ++i) {
    rs[i].t_s = 10.0 + 0.01 * static_cast<double>(i);
    rs[i].state = msg::SAFETY_STATE_TELEOPERATED;
    rs[i].reason = msg::SAFETY_REASON_ARMED;
    rs[i].controller_session_id = kHmi;
    rs[i].loop_overruns = 3 + static_cast<std::uint32_t>(i / 200);
  }
  return rs;
}

// The robot's loop held off for ~100 ms before record `at` (86 overruns at once, as CI saw).
void stall(std::vector<RobotStateRecord>& rs, std::size_t at, std::uint32_t overruns = 86) {
  for (std::size_t i = at; i < rs.size(); ++i) rs[i].loop_overruns += overruns;
}

// From record `from` for `n` records: SAFE_STOP with `reason` (control kept by `controller`).
void depart(std::vector<RobotStateRecord>& rs, std::size_t from, std::size_t n,
            std::uint32_t reason = msg::SAFETY_REASON_COMMAND_STALE,
            std::uint32_t state = msg::SAFETY_STATE_SAFE_STOP) {
  for (std::size_t i = from; i < from + n && i < rs.size(); ++i) {
    rs[i].state = state;
    rs[i].reason = reason;
  }
}

TEST(HeldWindow, when_the_hmi_holds_the_robot_throughout_expect_held) {
  const auto v = judge_held_window(held_run(), kHmi, true, "w");
  EXPECT_TRUE(v.failures.empty()) << v.failures.front();
  EXPECT_EQ(v.stall_overruns, 0U);
  EXPECT_EQ(v.summary, "w: 0 loop overruns in 200 steps");
}

TEST(HeldWindow, when_the_stale_departure_shows_one_state_before_the_stall_expect_excused) {
  auto rs = held_run();
  stall(rs, 81);
  depart(rs, 80, 50);  // measured: the stale step's state published 1 ms before its overruns
  EXPECT_TRUE(judge_held_window(rs, kHmi, true, "w").stall_departure_excused);
}

TEST(HeldWindow, when_a_host_stall_makes_the_command_stale_and_the_hmi_rearms_expect_excused) {
  auto rs = held_run();
  stall(rs, 80);
  depart(rs, 80, 60);  // 0.6 s in SAFE_STOP / BALANCING, then re-armed
  depart(rs, 100, 40, msg::SAFETY_REASON_NOT_ARMED, msg::SAFETY_STATE_BALANCING);
  const auto v = judge_held_window(rs, kHmi, true, "new session");
  EXPECT_TRUE(v.failures.empty()) << v.failures.front();
  EXPECT_TRUE(v.stall_departure_excused);
  EXPECT_EQ(v.stall_overruns, 86U);
  EXPECT_NE(v.summary.find("host stall, excused"), std::string::npos) << v.summary;
}

TEST(HeldWindow, when_the_stale_departure_shows_one_state_after_the_stall_expect_excused) {
  auto rs = held_run();
  stall(rs, 80);
  depart(rs, 81, 50);  // the next RobotState, 10 ms later
  EXPECT_TRUE(judge_held_window(rs, kHmi, true, "w").stall_departure_excused);
}

TEST(HeldWindow, when_the_command_goes_stale_without_a_host_stall_expect_a_failure) {
  auto rs = held_run();
  depart(rs, 80, 60);
  const auto v = judge_held_window(rs, kHmi, true, "w");
  ASSERT_EQ(v.failures.size(), 1U);
  EXPECT_EQ(v.failures[0], "w: left TELEOPERATED at t 10.800 (reason 5)");
}

TEST(HeldWindow, when_the_stale_departure_comes_long_after_the_stall_expect_a_failure) {
  auto rs = held_run();
  stall(rs, 40);
  depart(rs, 80, 60);  // 0.4 s later: not the stall's step
  EXPECT_FALSE(judge_held_window(rs, kHmi, true, "w").failures.empty());
}

TEST(HeldWindow, when_a_stall_comes_with_a_departure_for_another_reason_expect_a_failure) {
  auto rs = held_run();
  stall(rs, 80);
  depart(rs, 80, 60, msg::SAFETY_REASON_FOREIGN_SESSION);
  EXPECT_FALSE(judge_held_window(rs, kHmi, true, "w").failures.empty());
}

TEST(HeldWindow, when_the_robot_is_rearmed_under_another_session_expect_a_failure) {
  auto rs = held_run();
  stall(rs, 80);
  depart(rs, 80, 60);
  for (std::size_t i = 140; i < rs.size(); ++i) rs[i].controller_session_id = kAttacker;
  const auto v = judge_held_window(rs, kHmi, true, "w");
  ASSERT_EQ(v.failures.size(), 1U);
  EXPECT_NE(v.failures[0].find("not back in TELEOPERATED under the HMI's session"),
            std::string::npos)
      << v.failures[0];
  EXPECT_FALSE(v.stall_departure_excused);
}

TEST(HeldWindow, when_the_robot_does_not_return_after_a_stall_expect_a_failure) {
  auto rs = held_run();
  stall(rs, 80);
  depart(rs, 80, 120);
  EXPECT_FALSE(judge_held_window(rs, kHmi, true, "w").failures.empty());
}

TEST(HeldWindow, when_the_robot_leaves_again_after_the_excused_return_expect_a_failure) {
  auto rs = held_run();
  stall(rs, 80);
  depart(rs, 80, 30);
  depart(rs, 150, 20);
  const auto v = judge_held_window(rs, kHmi, true, "w");
  ASSERT_EQ(v.failures.size(), 1U);
  EXPECT_EQ(v.failures[0], "w: left TELEOPERATED at t 11.500 (reason 5)");
}

TEST(HeldWindow, when_control_moves_to_another_session_expect_a_failure) {
  auto rs = held_run();
  for (std::size_t i = 50; i < rs.size(); ++i) rs[i].controller_session_id = kAttacker;
  const auto v = judge_held_window(rs, kHmi, true, "w");
  ASSERT_EQ(v.failures.size(), 1U);
  EXPECT_NE(v.failures[0].find("control moved at t 10.500"), std::string::npos) << v.failures[0];
}

TEST(HeldWindow, when_the_robot_moves_or_travels_expect_a_failure) {
  auto rs = held_run();
  for (std::size_t i = 50; i < rs.size(); ++i) {
    rs[i].velocity_mps = 0.5;
    rs[i].position_m = 0.005 * static_cast<double>(i - 50);
  }
  const auto v = judge_held_window(rs, kHmi, true, "w");
  ASSERT_EQ(v.failures.size(), 2U);
  EXPECT_EQ(v.failures[0], "w: the robot moved");
  EXPECT_EQ(v.failures[1], "w: the robot travelled");
}

TEST(HeldWindow, when_the_attack_adds_overruns_expect_a_failure_and_after_an_attack_not_judged) {
  auto rs = held_run();
  for (std::size_t i = 0; i < rs.size(); ++i)
    rs[i].loop_overruns += static_cast<std::uint32_t>(i / 20);
  EXPECT_EQ(judge_held_window(rs, kHmi, true, "w").failures.size(), 1U);  // 9 > 2
  EXPECT_TRUE(judge_held_window(rs, kHmi, false, "w").failures.empty());
}

TEST(HeldWindow, when_a_quiet_window_after_it_is_as_overrun_expect_the_loaded_host_to_explain_it) {
  auto busy = held_run();
  for (std::size_t i = 0; i < busy.size(); ++i)
    busy[i].loop_overruns += static_cast<std::uint32_t>(i / 20);  // 9 over 200 steps: > 2
  const auto attack = judge_held_window(busy, kHmi, true, "attack");
  ASSERT_TRUE(attack.only_overruns_over_budget);
  const auto quiet_busy = judge_held_window(busy, kHmi, true, "quiet");
  EXPECT_TRUE(loaded_host_explains(attack, quiet_busy));
  // A clean quiet window: the attack added them, the failure stands.
  const auto quiet_clean = judge_held_window(held_run(), kHmi, true, "quiet");
  EXPECT_FALSE(loaded_host_explains(attack, quiet_clean));
  // A window that also lost control is never explained by load.
  auto lost = busy;
  for (std::size_t i = 100; i < lost.size(); ++i) lost[i].controller_session_id = kAttacker;
  const auto moved = judge_held_window(lost, kHmi, true, "attack");
  EXPECT_FALSE(moved.only_overruns_over_budget);
  EXPECT_FALSE(loaded_host_explains(moved, quiet_busy));
  // Too short a quiet window proves nothing.
  const std::vector<RobotStateRecord> few(busy.begin(), busy.begin() + 60);
  EXPECT_FALSE(loaded_host_explains(attack, judge_held_window(few, kHmi, true, "quiet")));
}

TEST(HeldWindow, when_only_the_stall_adds_overruns_expect_them_excused) {
  auto rs = held_run();
  stall(rs, 80, 40);
  const auto v = judge_held_window(rs, kHmi, true, "w");
  EXPECT_TRUE(v.failures.empty()) << v.failures.front();
  EXPECT_EQ(v.stall_overruns, 40U);
  EXPECT_FALSE(v.stall_departure_excused);
}

TEST(HeldWindow, when_no_state_arrived_expect_a_failure) {
  EXPECT_EQ(judge_held_window({}, kHmi, true, "w").failures.size(), 1U);
}

}  // namespace
}  // namespace satyrr::testing
