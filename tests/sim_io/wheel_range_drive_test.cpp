// A 20 m drive at the frame level with the stock +-12.5 rad wheel position range (label
// sim): the deployed BalanceController through the real MiniCheetahMotorSet on the
// VirtualCanBus, whose simulated firmware packs the reply position as the configured build
// does (wraps, or saturates at the rail). 12.5 rad of a 0.06 m wheel is 0.75 m: over 20 m
// the reply wraps ~13 times, or sits at the rail for 19 m. The estimator's x_w must still end
// on the plant's true distance (PositionTracker in the motor manager).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "frame_level_loop.hpp"

using namespace satyrr::test;
using satyrr::robot::Motor;
using satyrr::robot_io::PositionBeyondRange;

namespace {

constexpr double kDistanceM = 20.0;

struct DriveOutcome {
  double truth_m = 0.0;       // plant: wheel axle travel since the estimator's origin
  double x_w_m = 0.0;         // estimator
  double reported_rad = 0.0;  // wheel_left's last reply, as the firmware packed it
  double tracked_rad = 0.0;   // and as the motor manager tracked it (motor side)
  satyrr::robot_io::PositionTrackerState tracker;
  std::uint32_t motor_faults = 0;
  bool fallen = false;
  double max_abs_pitch_rad = 0.0;
};

DriveOutcome drive_20_m(PositionBeyondRange mode) {
  DeployedConfigs c = deployed_configs(false);
  for (auto m : {Motor::kWheelLeft, Motor::kWheelRight}) {
    auto& r = c.io.motors.motors[satyrr::robot::index(m)].ranges;
    EXPECT_DOUBLE_EQ(r.position_max_rad, 12.5) << "robot_io.yaml: the stock range";
    r.position_beyond_max = mode;  // firmware and motor manager alike
  }
  sio::SimBusConfig bus;
  bus.latency_s = 0.0002;
  bus.imu.max_chunks = 4;
  FrameLevelLoop loop(c, bus);
  const double x0 = loop.robot().truth().x_m;
  loop.run(1.0, velocity(0.0));
  for (int i = 0; i < 40 * 833 && loop.robot().truth().x_m - x0 < kDistanceM; ++i)
    loop.step(velocity(1.0));
  loop.run(3.0, velocity(0.0));  // stop and stand
  DriveOutcome o;
  o.truth_m = loop.robot().truth().x_m - x0;
  o.x_w_m = loop.estimate().x_m;
  const auto& mgr = loop.devices().motor_manager();
  o.tracker = mgr.position_tracker(Motor::kWheelLeft);
  o.reported_rad = o.tracker.reported_rad;
  o.tracked_rad = o.tracker.position_rad;
  for (auto f : loop.reading().motor_faults) o.motor_faults |= f;
  o.fallen = loop.fallen();
  o.max_abs_pitch_rad = loop.max_abs_pitch_rad();
  return o;
}

}  // namespace

TEST(WheelRangeDrive,
     when_20_m_driven_with_the_stock_range_and_a_wrapping_reply_expect_x_w_within_1_cm) {
  const DriveOutcome o = drive_20_m(PositionBeyondRange::kWrap);
  ASSERT_GE(o.truth_m, kDistanceM) << "the drive must cover the distance";
  EXPECT_FALSE(o.fallen);
  EXPECT_EQ(o.motor_faults, 0U);
  EXPECT_GE(o.tracker.wraps, 12U) << "333 rad of wheel travel: the reply wrapped every 25 rad";
  EXPECT_LT(std::abs(o.reported_rad), 12.5 + 1e-9) << "the reply itself stays in the range";
  EXPECT_NEAR(o.x_w_m, o.truth_m, 0.01);
  std::printf(
      "20 m drive, stock +-12.5 rad, reply wraps: truth %.4f m, x_w %.4f m, error %.2f mm; "
      "%llu wraps, last reply %.3f rad, tracked %.3f rad; max |pitch| %.2f deg\n",
      o.truth_m, o.x_w_m, (o.x_w_m - o.truth_m) * 1e3,
      static_cast<unsigned long long>(o.tracker.wraps), o.reported_rad, o.tracked_rad,
      o.max_abs_pitch_rad * 180.0 / M_PI);
}

TEST(WheelRangeDrive,
     when_20_m_driven_with_the_stock_range_and_a_saturating_reply_expect_x_w_within_0p5_pct) {
  const DriveOutcome o = drive_20_m(PositionBeyondRange::kSaturate);
  ASSERT_GE(o.truth_m, kDistanceM);
  EXPECT_FALSE(o.fallen);
  EXPECT_EQ(o.motor_faults, 0U);
  EXPECT_DOUBLE_EQ(o.reported_rad, 12.5) << "the reply sits at the rail";
  EXPECT_GT(o.tracker.rail_replies, 15U * 833U) << "most of the drive integrated at the rail";
  EXPECT_NEAR(o.x_w_m, o.truth_m, 0.005 * o.truth_m);
  std::printf(
      "20 m drive, stock +-12.5 rad, reply saturates: truth %.4f m, x_w %.4f m, error %.2f mm "
      "(%.3f %%); "
      "%llu replies at the rail; max |pitch| %.2f deg\n",
      o.truth_m, o.x_w_m, (o.x_w_m - o.truth_m) * 1e3, 100.0 * (o.x_w_m - o.truth_m) / o.truth_m,
      static_cast<unsigned long long>(o.tracker.rail_replies), o.max_abs_pitch_rad * 180.0 / M_PI);
}
