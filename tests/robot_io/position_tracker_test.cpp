// PositionTracker over real reply codes: a true motor position beyond +-P_MAX is packed by
// encode_reply as the firmware build does (wrapping or saturating), decoded by
// decode_reply as the motor manager does, and fed to track_position.
#include "satyrr/robot_io/position_tracker.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

using namespace satyrr::robot_io;

namespace {

constexpr std::int64_t kReplyNs = 1'200'480;  // 833 Hz

MotorRanges ranges(PositionBeyondRange mode) {
  MotorRanges r;  // stock: +-12.5 rad, +-65 rad/s
  r.position_beyond_max = mode;
  return r;
}

// The reply of a motor at `position_rad` moving at `velocity_radps`, through the codec.
MotorReply reply(const MotorRanges& r, double position_rad, double velocity_radps) {
  MotorReply m;
  m.motor_id = 3;
  m.position_rad = position_rad;
  m.velocity_radps = velocity_radps;
  MotorReply out;
  EXPECT_TRUE(decode_reply(encode_reply(0, m, r), r, out));
  return out;
}

struct Drive {
  MotorRanges r;
  PositionTrackerState s;
  double truth_rad = 0.0;
  std::int64_t t_ns = 0;
  double max_error_rad = 0.0;

  explicit Drive(PositionBeyondRange mode, double start_rad = 0.0)
      : r(ranges(mode)), truth_rad(start_rad) {}
  // One reply period at `v`; the reply is fed unless `missed`. Returns the tracked position.
  double step(double v, bool missed = false) {
    truth_rad += v * static_cast<double>(kReplyNs) * 1e-9;
    t_ns += kReplyNs;
    if (missed) return s.position_rad;
    const MotorReply m = reply(r, truth_rad, v);
    const double p = track_position(s, r, m.position_rad, m.velocity_radps, t_ns);
    max_error_rad = std::max(max_error_rad, std::abs(p - truth_rad));
    return p;
  }
};

}  // namespace

TEST(MiniCheetahReplyPosition,
     when_wrapping_build_passes_p_max_expect_low_16_bits_of_the_unclamped_code) {
  const MotorRanges r = ranges(PositionBeyondRange::kWrap);
  const double lsb = position_lsb_rad(r);
  const double period = position_wrap_period_rad(r);
  EXPECT_NEAR(period, 25.0 * 65536.0 / 65535.0, 1e-12);
  // 12.5 rad + 3 codes: code 65535 + 3 = 65538 -> 2 after the 16-bit truncation.
  const CanFrame f = encode_reply(0, MotorReply{3, 12.5 + 3.5 * lsb, 0.0, 0.0}, r);
  EXPECT_EQ((f.data[1] << 8) | f.data[2], 2);
  // Below -P_MAX: (int) truncates toward zero, then two's complement: -3.5 codes -> -3 -> 65533.
  const CanFrame g = encode_reply(0, MotorReply{3, -12.5 - 3.5 * lsb, 0.0, 0.0}, r);
  EXPECT_EQ((g.data[1] << 8) | g.data[2], 65533);
  MotorReply out;
  ASSERT_TRUE(decode_reply(encode_reply(0, MotorReply{3, 30.0, 0.0, 0.0}, r), r, out));
  EXPECT_NEAR(out.position_rad, 30.0 - period, lsb) << "one period down";
}

TEST(MiniCheetahReplyPosition, when_saturating_build_passes_p_max_expect_reply_at_the_rail) {
  const MotorRanges r = ranges(PositionBeyondRange::kSaturate);
  MotorReply out;
  ASSERT_TRUE(decode_reply(encode_reply(0, MotorReply{3, 30.0, 0.0, 0.0}, r), r, out));
  EXPECT_DOUBLE_EQ(out.position_rad, 12.5);
  ASSERT_TRUE(decode_reply(encode_reply(0, MotorReply{3, -30.0, 0.0, 0.0}, r), r, out));
  EXPECT_DOUBLE_EQ(out.position_rad, -12.5);
}

TEST(PositionTracker, when_wrapping_reply_crosses_the_boundary_forward_expect_continuous_position) {
  Drive d(PositionBeyondRange::kWrap);
  for (int i = 0; i < 3000; ++i) d.step(20.0);  // 72 rad: 3 wraps
  EXPECT_NEAR(d.s.position_rad, d.truth_rad, position_lsb_rad(d.r));
  EXPECT_EQ(d.s.wraps, 3U);
  EXPECT_EQ(d.s.turns, 3);
  EXPECT_LT(d.max_error_rad, position_lsb_rad(d.r)) << "exact to the encoder at every reply";
  EXPECT_FALSE(d.s.mismatch);
}

TEST(PositionTracker,
     when_wrapping_reply_crosses_the_boundary_backward_and_back_expect_continuous_position) {
  Drive d(PositionBeyondRange::kWrap);
  for (int i = 0; i < 2000; ++i) d.step(-20.0);  // -48 rad: below -P_MAX twice
  EXPECT_NEAR(d.s.position_rad, d.truth_rad, position_lsb_rad(d.r));
  EXPECT_EQ(d.s.turns, -2);
  for (int i = 0; i < 2000; ++i) d.step(20.0);  // back to 0 through both boundaries
  EXPECT_NEAR(d.s.position_rad, 0.0, 2 * position_lsb_rad(d.r));
  EXPECT_EQ(d.s.turns, 0);
  EXPECT_EQ(d.s.wraps, 4U);
  EXPECT_LT(d.max_error_rad, position_lsb_rad(d.r));
}

TEST(PositionTracker, when_wrapping_reply_oscillates_on_the_boundary_expect_no_false_turns) {
  Drive d(PositionBeyondRange::kWrap, 12.45);
  for (int i = 0; i < 4000; ++i) d.step(3.0 * std::sin(i * 0.01));  // +-0.36 rad around 12.5
  EXPECT_LT(d.max_error_rad, position_lsb_rad(d.r));
  EXPECT_GT(d.s.wraps, 2U) << "the test must cross the boundary";
  EXPECT_FALSE(d.s.mismatch);
}

TEST(PositionTracker, when_replies_are_missed_across_the_boundary_expect_the_turn_still_counted) {
  Drive d(PositionBeyondRange::kWrap, 10.0);
  d.step(60.0);
  // 40 replies lost (48 ms) at 60 rad/s: 2.9 rad travelled unseen, across +P_MAX.
  for (int i = 0; i < 40; ++i) d.step(60.0, true);
  d.step(60.0);
  EXPECT_GT(d.truth_rad, 12.5 + 0.5);
  EXPECT_NEAR(d.s.position_rad, d.truth_rad, position_lsb_rad(d.r));
  EXPECT_EQ(d.s.turns, 1);
  // Worst case the design claims: lost replies for 0.15 s at the velocity range's 65 rad/s
  // (9.75 rad, below W / 2 = 12.5 rad), while the speed changes from 65 to 45 rad/s.
  Drive e(PositionBeyondRange::kWrap, -5.0);
  e.step(65.0);
  for (int i = 0; i < 125; ++i) e.step(65.0 - 20.0 * i / 125.0, true);
  e.step(45.0);
  EXPECT_NEAR(e.s.position_rad, e.truth_rad, position_lsb_rad(e.r));
}

TEST(PositionTracker,
     when_saturating_reply_sits_at_the_rail_expect_velocity_integrated_then_reanchored) {
  Drive d(PositionBeyondRange::kSaturate);
  for (int i = 0; i < 2500; ++i) d.step(15.013);  // 45 rad: at the rail from 12.5 rad on
  EXPECT_GT(d.s.rail_replies, 1700U);
  const double error_at_rail = std::abs(d.s.position_rad - d.truth_rad);
  EXPECT_LT(error_at_rail, 0.005 * (d.truth_rad - 12.5))
      << "within 0.5 % of the distance beyond the rail";
  EXPECT_GE(d.s.position_rad, 12.5) << "never inside the range while at the rail";
  for (int i = 0; i < 2500; ++i) d.step(-15.013);  // back inside
  EXPECT_EQ(d.s.rail_exits, 1U);
  EXPECT_LT(std::abs(d.s.last_reanchor_step_rad), 0.005 * 2 * (45.0 - 12.5))
      << "the integration's drift";
  EXPECT_NEAR(d.s.position_rad, d.truth_rad, position_lsb_rad(d.r)) << "re-anchored to the encoder";
  EXPECT_FALSE(d.s.mismatch);
  std::printf(
      "saturating: %.4f rad off after 32.5 rad at the rail (%.3f %%), re-anchor step %.4f rad\n",
      error_at_rail, 100.0 * error_at_rail / 32.5, d.s.last_reanchor_step_rad);
}

TEST(PositionTracker, when_saturating_reply_enters_and_leaves_the_negative_rail_expect_the_same) {
  Drive d(PositionBeyondRange::kSaturate);
  for (int i = 0; i < 2000; ++i) d.step(-15.013);
  EXPECT_LE(d.s.position_rad, -12.5);
  EXPECT_LT(std::abs(d.s.position_rad - d.truth_rad), 0.005 * (-12.5 - d.truth_rad));
  for (int i = 0; i < 2000; ++i) d.step(15.013);
  EXPECT_EQ(d.s.rail_exits, 1U);
  EXPECT_NEAR(d.s.position_rad, d.truth_rad, position_lsb_rad(d.r));
}

TEST(PositionTracker, when_saturating_reply_is_missed_at_the_rail_expect_integration_over_the_gap) {
  Drive d(PositionBeyondRange::kSaturate, 12.0);
  for (int i = 0; i < 100; ++i) d.step(10.0);
  for (int i = 0; i < 3; ++i) d.step(10.0, true);
  for (int i = 0; i < 100; ++i) d.step(10.0);
  EXPECT_NEAR(d.s.position_rad, d.truth_rad, 0.01);
}

TEST(PositionTracker, when_the_firmware_saturates_but_wrap_is_configured_expect_mismatch) {
  Drive d(PositionBeyondRange::kWrap, 12.0);
  d.r.position_beyond_max = PositionBeyondRange::kWrap;
  const MotorRanges firmware = ranges(PositionBeyondRange::kSaturate);
  for (int i = 0; i < 200 && !d.s.mismatch; ++i) {
    d.truth_rad += 10.0 * kReplyNs * 1e-9;
    d.t_ns += kReplyNs;
    const MotorReply m = reply(firmware, d.truth_rad, 10.0);
    track_position(d.s, d.r, m.position_rad, m.velocity_radps, d.t_ns);
  }
  EXPECT_TRUE(d.s.mismatch);
  // At standstill on the rail a wrapping build's stream looks the same: no mismatch.
  Drive still(PositionBeyondRange::kWrap, 12.5);
  for (int i = 0; i < 100; ++i) still.step(0.0);
  EXPECT_FALSE(still.s.mismatch);
}

TEST(PositionTracker, when_the_firmware_wraps_but_saturate_is_configured_expect_mismatch) {
  Drive d(PositionBeyondRange::kSaturate, 12.0);
  const MotorRanges firmware = ranges(PositionBeyondRange::kWrap);
  for (int i = 0; i < 200 && !d.s.mismatch; ++i) {
    d.truth_rad += 10.0 * kReplyNs * 1e-9;
    d.t_ns += kReplyNs;
    const MotorReply m = reply(firmware, d.truth_rad, 10.0);
    track_position(d.s, d.r, m.position_rad, m.velocity_radps, d.t_ns);
  }
  EXPECT_TRUE(d.s.mismatch);
}

TEST(PositionTracker, when_hip_stays_inside_the_range_expect_reported_position_unchanged) {
  for (auto mode : {PositionBeyondRange::kWrap, PositionBeyondRange::kSaturate}) {
    Drive d(mode, -0.8);
    for (int i = 0; i < 1000; ++i) d.step(2.0 * std::cos(i * 0.01));
    const MotorReply m = reply(d.r, d.truth_rad, 0.0);
    EXPECT_DOUBLE_EQ(d.s.position_rad, d.s.reported_rad);
    EXPECT_NEAR(d.s.reported_rad, m.position_rad, position_lsb_rad(d.r));
    EXPECT_EQ(d.s.wraps + d.s.rail_replies, 0U);
  }
}
