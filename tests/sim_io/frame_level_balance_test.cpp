// Closed loop with every device simulated at the protocol level (label sim): the deployed
// BalanceController, the real MiniCheetahMotorSet on the VirtualCanBus (Mini Cheetah frames
// to simulated firmware on the plant), the robot's IMU samples as VN-100 packets through
// the real parser. Physical outcomes are asserted on the plant's ground truth.
#include <gtest/gtest.h>

#include <chrono>
#include <cstdio>

#include "frame_level_loop.hpp"

using namespace satyrr::test;
using satyrr::robot::Motor;

namespace {
constexpr double kDeg = M_PI / 180.0;

sio::SimBusConfig realistic_bus() {
  sio::SimBusConfig b;
  b.latency_s = 0.0002;
  b.imu.max_chunks = 4;  // serial reads split packets
  return b;
}
}  // namespace

TEST(FrameLevelBalance,
     when_0p5mps_commanded_over_can_frames_and_vn100_packets_expect_balanced_and_tracking) {
  FrameLevelLoop loop(deployed_configs(), realistic_bus());
  const auto t0 = std::chrono::steady_clock::now();
  loop.run(1.0, velocity(0.0));
  loop.run(5.0, velocity(0.5));
  const double wall_s =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  const double timed_sim_s = loop.robot().plant().time_s();
  double mean_xd = 0.0;
  const int n = static_cast<int>(std::lround(1.0 / loop.period_s()));
  for (int i = 0; i < n; ++i) {
    loop.step(velocity(0.5));
    mean_xd += loop.robot().truth().xd_mps / n;
  }
  EXPECT_LT(loop.max_abs_pitch_rad(), 10.0 * kDeg) << "|theta| must stay below 10 deg throughout";
  EXPECT_FALSE(loop.fallen());
  EXPECT_NEAR(mean_xd, 0.5, 0.05) << "mean wheel speed over the last second";
  EXPECT_EQ(loop.frame_count_violations(), 0U)
      << "exactly one command and at most one reply per motor per cycle";
  const auto& bus = loop.devices().bus().stats();
  const auto& mgr = loop.devices().motor_manager();
  for (auto m : {Motor::kHipLeft, Motor::kHipRight, Motor::kWheelLeft, Motor::kWheelRight}) {
    const auto i = satyrr::robot::index(m);
    // enable(): one enter-motor-mode exchange per motor, then one command + one reply per cycle.
    EXPECT_EQ(bus.motors[i].commands_sent, loop.cycles() + 1) << "motor " << i;
    EXPECT_EQ(bus.motors[i].replies_delivered, loop.cycles() + 1) << "motor " << i;
    EXPECT_EQ(mgr.stats(m).missed_replies, 0U) << "motor " << i;
    EXPECT_EQ(mgr.stats(m).late_replies, 0U) << "motor " << i;
    EXPECT_EQ(loop.reading().motor_faults[i], 0U) << "motor " << i;
  }
  const auto& imu = loop.devices().packet_imu();
  EXPECT_GT(imu.parser_stats().packets, 1390U) << "200 Hz for 7 s through the parser";
  EXPECT_EQ(imu.parser_stats().packets, imu.stream_stats().packets_encoded);
  EXPECT_EQ(imu.parser_stats().crc_failures, 0U);
  std::printf(
      "frame level: max |pitch| %.2f deg, mean xd %.3f m/s, %llu cycles, %llu IMU packets; "
      "lock-step %.1f s simulated in %.2f s wall = %.1fx real time\n",
      loop.max_abs_pitch_rad() / kDeg, mean_xd, static_cast<unsigned long long>(loop.cycles()),
      static_cast<unsigned long long>(imu.parser_stats().packets), timed_sim_s, wall_s,
      timed_sim_s / wall_s);
}

TEST(FrameLevelBalance,
     when_1pct_of_frames_dropped_expect_balanced_and_missed_replies_equal_lost_exchanges) {
  sio::SimBusConfig bus = realistic_bus();
  bus.drop_probability = 0.01;
  bus.seed = 7;
  FrameLevelLoop loop(deployed_configs(), bus);
  const sio::VirtualBusStats after_enable = loop.devices().bus().stats();
  loop.run(1.0, velocity(0.0));
  loop.run(4.0, velocity(0.5));
  EXPECT_LT(loop.max_abs_pitch_rad(), 10.0 * kDeg);
  EXPECT_FALSE(loop.fallen());
  EXPECT_NEAR(loop.robot().truth().xd_mps, 0.5, 0.1);
  const auto& s = loop.devices().bus().stats();
  std::uint64_t lost_total = 0;
  for (auto m : {Motor::kHipLeft, Motor::kHipRight, Motor::kWheelLeft, Motor::kWheelRight}) {
    const auto i = satyrr::robot::index(m);
    // A dropped command gets no reply; a dropped reply never arrives: both are one missed reply.
    const std::uint64_t dropped_replies =
        s.motors[i].replies_dropped - after_enable.motors[i].replies_dropped;
    const std::uint64_t dropped_commands =
        s.motors[i].commands_dropped - after_enable.motors[i].commands_dropped;
    const auto& st = loop.devices().motor_manager().stats(m);
    EXPECT_EQ(st.missed_replies, dropped_replies + dropped_commands) << "motor " << i;
    EXPECT_EQ(loop.reading().missed_replies[i], st.missed_replies) << "motor " << i;
    EXPECT_EQ(st.late_replies, 0U) << "motor " << i;
    lost_total += dropped_replies + dropped_commands;
    std::printf("motor %zu: %llu commands dropped, %llu replies dropped, %llu missed replies\n", i,
                static_cast<unsigned long long>(dropped_commands),
                static_cast<unsigned long long>(dropped_replies),
                static_cast<unsigned long long>(st.missed_replies));
  }
  // 4 motors x ~4165 cycles x 2 frames x 1 %: ~330 lost exchanges expected.
  EXPECT_GT(lost_total, 200U);
  EXPECT_LT(lost_total, 480U);
}

TEST(FrameLevelBalance,
     when_same_run_on_frame_level_and_direct_plant_backends_expect_same_trajectory) {
  // The frame level adds quantisation (16-bit position, 12-bit velocity and torque), bus
  // latency in the reply stamps and float32 IMU fields; the motion must not change beyond that.
  const DeployedConfigs c = deployed_configs();
  FrameLevelLoop frames(c, realistic_bus());
  ss::SimulatedRobot direct(c.sim);
  satyrr::robot::RobotLoop<satyrr::robot::ControllerCore> direct_loop(
      direct, satyrr::robot::loop_period_from_seconds(c.control.loop_period_s), c.control);
  direct.motors().enable();
  double max_pitch_diff = 0.0, max_xd_diff = 0.0;
  for (int k = 0; k < 4 * 833; ++k) {
    const auto v = velocity(k < 833 ? 0.0 : 0.5);
    frames.step(v);
    direct_loop.core().set_reference(v);
    direct_loop.step(direct.now_mono_ns(), direct.now_mono_ns());
    max_pitch_diff = std::max(
        max_pitch_diff, std::abs(frames.robot().truth().pitch_rad - direct.truth().pitch_rad));
    max_xd_diff =
        std::max(max_xd_diff, std::abs(frames.robot().truth().xd_mps - direct.truth().xd_mps));
  }
  EXPECT_LT(max_pitch_diff, 0.2 * kDeg);
  EXPECT_LT(max_xd_diff, 0.02);
  std::printf(
      "frame level vs direct plant backends: max pitch difference %.3f deg, max speed difference "
      "%.4f m/s\n",
      max_pitch_diff / kDeg, max_xd_diff);
}
