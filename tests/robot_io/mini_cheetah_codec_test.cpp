// Golden-byte tests for the Mini Cheetah codec. Every vector below was worked out by hand
// from the protocol definition in mini_cheetah_codec.hpp:
//   u = (int)((x - x_min) * (2^bits - 1) / (x_max - x_min)),  x clamped first.
// Classic ranges: P +-12.5 rad (16 bit), V +-65 rad/s, KP 0..500, KD 0..5, T +-18 N m (12 bit).
#include "satyrr/robot_io/mini_cheetah_codec.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <limits>
#include <string>

using satyrr::robot::MotorCommand;
using namespace satyrr::robot_io;

namespace {

const MotorRanges kClassic{};

std::string hex(const CanFrame& f) {
  std::string s;
  char b[4];
  for (std::size_t i = 0; i < f.dlc; ++i) {
    std::snprintf(b, sizeof b, i ? " %02X" : "%02X", f.data[i]);
    s += b;
  }
  return s;
}

CanFrame frame(std::uint32_t id, std::initializer_list<std::uint8_t> bytes) {
  CanFrame f;
  f.id = id;
  f.dlc = static_cast<std::uint8_t>(bytes.size());
  std::size_t i = 0;
  for (auto b : bytes) f.data[i++] = b;
  return f;
}

std::string encode(double p, double v, double kp, double kd, double t,
                   const MotorRanges& r = kClassic) {
  const CanFrame f = encode_command(0x01, MotorCommand{p, v, kp, kd, t}, r);
  EXPECT_EQ(f.id, 0x01U);
  EXPECT_EQ(f.dlc, 8);
  return hex(f);
}

}  // namespace

// ---- commands -------------------------------------------------------------------------

TEST(MiniCheetahCommand, when_all_zero_expect_mid_scale_position_velocity_torque) {
  // p: 12.5*65535/25 = 32767.5 -> 0x7FFF; v: 65*4095/130 = 2047.5 -> 0x7FF; kp = kd = 0;
  // t: 18*4095/36 = 2047.5 -> 0x7FF.
  // [7F][FF][7F][F|0][00][00][0|7][FF]  (v[3:0]=F kp[11:8]=0, kd[3:0]=0 t[11:8]=7)
  EXPECT_EQ(encode(0, 0, 0, 0, 0), "7F FF 7F F0 00 00 07 FF");
}

TEST(MiniCheetahCommand, when_every_field_at_its_maximum_expect_all_ones) {
  // every quantity at x_max -> 2^bits - 1: p 0xFFFF, v/kp/kd/t 0xFFF.
  // [FF][FF][FF][F|F][FF][FF][F|F][FF]  -- not a special frame: byte 7 is FF, not FC..FE.
  EXPECT_EQ(encode(12.5, 65, 500, 5, 18), "FF FF FF FF FF FF FF FF");
  SpecialFrame kind{};
  EXPECT_FALSE(is_special(encode_command(1, MotorCommand{12.5, 65, 500, 5, 18}, kClassic), kind));
}

TEST(MiniCheetahCommand, when_every_field_at_its_minimum_expect_all_zeros) {
  // x = x_min -> 0 in every field.
  EXPECT_EQ(encode(-12.5, -65, 0, 0, -18), "00 00 00 00 00 00 00 00");
}

TEST(MiniCheetahCommand, when_fields_beyond_range_expect_clamped_before_packing) {
  // p=100 -> 12.5 -> 0xFFFF; v=-1000 -> -65 -> 0x000; kp=1e4 -> 500 -> 0xFFF;
  // kd=-3 -> 0 -> 0x000; t=50 -> 18 -> 0xFFF.
  // [FF][FF][00][0|F][FF][00][0|F][FF]
  EXPECT_EQ(encode(100, -1000, 1e4, -3, 50), "FF FF 00 0F FF 00 0F FF");
}

TEST(MiniCheetahCommand, when_quarter_points_expect_truncated_codes) {
  // p=6.25: 18.75*65535/25 = 49151.25 -> 0xBFFF; v=-32.5: 32.5*4095/130 = 1023.75 -> 0x3FF;
  // kp=250: 2047.5 -> 0x7FF; kd=1.25: 1023.75 -> 0x3FF; t=9: 27*4095/36 = 3071.25 -> 0xBFF.
  // [BF][FF][3F][F|7][FF][3F][F|B][FF]
  EXPECT_EQ(encode(6.25, -32.5, 250, 1.25, 9), "BF FF 3F F7 FF 3F FB FF");
}

TEST(MiniCheetahCommand, when_typical_hip_hold_expect_hand_computed_bytes) {
  // p=1: 13.5*65535/25 = 35388.9 -> 35388 = 0x8A3C; v=0 -> 0x7FF; kp=50: 409.5 -> 0x199;
  // kd=1: 4095/5 = 819 = 0x333; t=-2: 16*4095/36 = 1820 = 0x71C.
  // [8A][3C][7F][F|1][99][33][3|7][1C]
  EXPECT_EQ(encode(1, 0, 50, 1, -2), "8A 3C 7F F1 99 33 37 1C");
}

TEST(MiniCheetahCommand, when_motor_has_other_firmware_ranges_expect_its_own_scaling) {
  // Ranges P +-25, V +-45, KP 0..500, KD 0..5, T +-24.
  // p=12.5: 37.5*65535/50 = 49151.25 -> 0xBFFF; v=0: 45*4095/90 = 2047.5 -> 0x7FF;
  // kp=kd=0; t=-24 -> 0.  [BF][FF][7F][F|0][00][00][0|0][00]
  const MotorRanges wide{25.0, 45.0, 500.0, 5.0, 24.0};
  EXPECT_EQ(encode(12.5, 0, 0, 0, -24, wide), "BF FF 7F F0 00 00 00 00");
  // Same command under the classic ranges: p=12.5 is the top of the range.
  EXPECT_EQ(encode(12.5, 0, 0, 0, -24), "FF FF 7F F0 00 00 00 00");
}

TEST(MiniCheetahCommand, when_field_is_nan_expect_value_nearest_zero_not_range_bottom) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  // NaN everywhere -> p 0x7FFF, v 0x7FF, kp 0, kd 0, t 0x7FF: the zero command.
  EXPECT_EQ(encode(nan, nan, nan, nan, nan), "7F FF 7F F0 00 00 07 FF");
}

TEST(MiniCheetahCommand, when_decoded_expect_original_within_one_quantum) {
  const MotorCommand in{1.234, -7.5, 123.0, 2.2, -3.3};
  MotorCommand out;
  ASSERT_TRUE(decode_command(encode_command(3, in, kClassic), kClassic, out));
  EXPECT_NEAR(out.position_rad, in.position_rad, 25.0 / 65535.0);
  EXPECT_NEAR(out.velocity_radps, in.velocity_radps, 130.0 / 4095.0);
  EXPECT_NEAR(out.kp_nm_per_rad, in.kp_nm_per_rad, 500.0 / 4095.0);
  EXPECT_NEAR(out.kd_nm_s_per_rad, in.kd_nm_s_per_rad, 5.0 / 4095.0);
  EXPECT_NEAR(out.torque_ff_nm, in.torque_ff_nm, 36.0 / 4095.0);
}

// ---- special frames ---------------------------------------------------------------------

TEST(MiniCheetahSpecial, when_enter_exit_zero_expect_seven_ff_and_fc_fd_fe) {
  EXPECT_EQ(hex(encode_special(2, SpecialFrame::kEnterMotorMode)), "FF FF FF FF FF FF FF FC");
  EXPECT_EQ(hex(encode_special(2, SpecialFrame::kExitMotorMode)), "FF FF FF FF FF FF FF FD");
  EXPECT_EQ(hex(encode_special(2, SpecialFrame::kSetZero)), "FF FF FF FF FF FF FF FE");
  EXPECT_EQ(encode_special(2, SpecialFrame::kSetZero).id, 2U);
  SpecialFrame kind{};
  ASSERT_TRUE(is_special(frame(2, {0xFF, 0xFF, 0xFF, 0xFF, 0xFF, 0xFF, 0xFF, 0xFD}), kind));
  EXPECT_EQ(kind, SpecialFrame::kExitMotorMode);
  EXPECT_FALSE(is_special(frame(2, {0xFF, 0xFF, 0xFF, 0xFF, 0xFF, 0xFF, 0xFE, 0xFC}), kind));
  EXPECT_FALSE(is_special(frame(2, {0xFF, 0xFF, 0xFF, 0xFF, 0xFF, 0xFF, 0xFF}), kind));
}

// ---- replies ----------------------------------------------------------------------------

TEST(MiniCheetahReply, when_mid_scale_codes_expect_values_just_below_zero) {
  // [01][7F FF][7F][F|7][FF]: p=0x7FFF, v=0x7FF, t=0x7FF.
  MotorReply r;
  ASSERT_TRUE(decode_reply(frame(0, {0x01, 0x7F, 0xFF, 0x7F, 0xF7, 0xFF}), kClassic, r));
  EXPECT_EQ(r.motor_id, 1);
  EXPECT_NEAR(r.position_rad, 32767.0 * 25.0 / 65535.0 - 12.5, 1e-12);   // -1.9074e-4
  EXPECT_NEAR(r.velocity_radps, 2047.0 * 130.0 / 4095.0 - 65.0, 1e-12);  // -0.015873
  EXPECT_NEAR(r.torque_nm, 2047.0 * 36.0 / 4095.0 - 18.0, 1e-12);        // -0.0043956
  EXPECT_NEAR(r.position_rad, -1.9074e-4, 1e-8);
}

TEST(MiniCheetahReply, when_all_ones_expect_range_maxima) {
  MotorReply r;
  ASSERT_TRUE(decode_reply(frame(0, {0x02, 0xFF, 0xFF, 0xFF, 0xFF, 0xFF}), kClassic, r));
  EXPECT_EQ(r.motor_id, 2);
  EXPECT_DOUBLE_EQ(r.position_rad, 12.5);
  EXPECT_DOUBLE_EQ(r.velocity_radps, 65.0);
  EXPECT_DOUBLE_EQ(r.torque_nm, 18.0);
}

TEST(MiniCheetahReply, when_all_zeros_expect_range_minima) {
  MotorReply r;
  ASSERT_TRUE(decode_reply(frame(0, {0x03, 0x00, 0x00, 0x00, 0x00, 0x00}), kClassic, r));
  EXPECT_EQ(r.motor_id, 3);
  EXPECT_DOUBLE_EQ(r.position_rad, -12.5);
  EXPECT_DOUBLE_EQ(r.velocity_radps, -65.0);
  EXPECT_DOUBLE_EQ(r.torque_nm, -18.0);
}

TEST(MiniCheetahReply, when_split_nibble_codes_expect_hand_computed_values) {
  // [04][BF FF][3F][F|B][FF]: p=0xBFFF=49151 -> 6.249905 rad; v=0x3FF=1023 -> -32.524 rad/s;
  // t=0xBFF=3071 -> 8.9978 N m.
  MotorReply r;
  ASSERT_TRUE(decode_reply(frame(0, {0x04, 0xBF, 0xFF, 0x3F, 0xFB, 0xFF}), kClassic, r));
  EXPECT_NEAR(r.position_rad, 6.249905, 1e-6);  // 18.75 - 0.25*25/65535 - 12.5
  EXPECT_NEAR(r.velocity_radps, -32.52381, 1e-5);
  EXPECT_NEAR(r.torque_nm, 8.99780, 1e-5);
}

TEST(MiniCheetahReply, when_torque_code_0x71C_expect_exactly_minus_two) {
  // [05][8A 3C][80][0|7][1C]: p=35388 -> 0.999657; v=0x800=2048 -> +0.015873;
  // t=0x71C=1820 -> 1820*36/4095 - 18 = 16 - 18 = -2 exactly.
  MotorReply r;
  ASSERT_TRUE(decode_reply(frame(0, {0x05, 0x8A, 0x3C, 0x80, 0x07, 0x1C}), kClassic, r));
  EXPECT_NEAR(r.position_rad, 0.999657, 1e-6);  // 13.5 - 0.9*25/65535 - 12.5
  EXPECT_NEAR(r.velocity_radps, 0.015873, 1e-6);
  EXPECT_DOUBLE_EQ(r.torque_nm, -2.0);
}

TEST(MiniCheetahReply, when_encoded_expect_hand_computed_bytes) {
  // id 6, p=-6.25: 6.25*65535/25 = 16383.75 -> 0x3FFF; v=32.5: 97.5*4095/130 = 3071.25 ->
  // 0xBFF; t=-9: 9*4095/36 = 1023.75 -> 0x3FF.  [06][3F FF][BF][F|3][FF]
  const CanFrame f = encode_reply(0x00, MotorReply{6, -6.25, 32.5, -9.0}, kClassic);
  EXPECT_EQ(f.id, 0x00U);
  EXPECT_EQ(hex(f), "06 3F FF BF F3 FF");
}

TEST(MiniCheetahReply, when_encoded_beyond_range_by_a_saturating_build_expect_clamped) {
  // p=20 -> 0xFFFF, v=-70 -> 0x000, t=30 -> 0xFFF.  [07][FF FF][00][0|F][FF]
  MotorRanges saturating;
  saturating.position_beyond_max = PositionBeyondRange::kSaturate;
  EXPECT_EQ(hex(encode_reply(0, MotorReply{7, 20.0, -70.0, 30.0}, saturating)),
            "07 FF FF 00 0F FF");
}

TEST(MiniCheetahReply,
     when_encoded_beyond_range_by_the_stock_wrapping_build_expect_position_wrapped) {
  // p=20: 32.5*65535/25 = 85195.5 -> 85195, low 16 bits 19659 = 0x4CCB; v and t clamped as
  // by the saturating build (position_beyond_max is about the position).  [07][4C CB][00][0|F][FF]
  EXPECT_EQ(hex(encode_reply(0, MotorReply{7, 20.0, -70.0, 30.0}, kClassic)), "07 4C CB 00 0F FF");
}

TEST(MiniCheetahReply, when_decoded_with_other_ranges_expect_other_scaling) {
  // Same bytes as the all-ones reply under P +-25, V +-45, T +-24.
  const MotorRanges wide{25.0, 45.0, 500.0, 5.0, 24.0};
  MotorReply r;
  ASSERT_TRUE(decode_reply(frame(0, {0x02, 0xFF, 0xFF, 0xFF, 0xFF, 0xFF}), wide, r));
  EXPECT_DOUBLE_EQ(r.position_rad, 25.0);
  EXPECT_DOUBLE_EQ(r.velocity_radps, 45.0);
  EXPECT_DOUBLE_EQ(r.torque_nm, 24.0);
}

TEST(MiniCheetahReply, when_frame_too_short_expect_rejected) {
  MotorReply r;
  EXPECT_FALSE(decode_reply(frame(0, {0x01, 0x7F, 0xFF, 0x7F, 0xF7}), kClassic, r));
}
