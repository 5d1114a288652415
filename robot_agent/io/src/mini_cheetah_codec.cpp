#include "satyrr/robot_io/mini_cheetah_codec.hpp"

#include <algorithm>

namespace satyrr::robot_io {

std::uint32_t float_to_uint(double x, double x_min, double x_max, int bits) {
  const double span = x_max - x_min;
  const double full = static_cast<double>((1U << bits) - 1U);
  if (!(span > 0.0)) return 0U;
  // NaN becomes the in-range value nearest zero (never the bottom of the range, which for
  // a symmetric torque range would be full negative torque).
  const double safe = (x != x) ? std::clamp(0.0, x_min, x_max) : std::clamp(x, x_min, x_max);
  const double u = (safe - x_min) * full / span;
  return static_cast<std::uint32_t>(std::clamp(u, 0.0, full));
}

double uint_to_float(std::uint32_t u, double x_min, double x_max, int bits) {
  const double span = x_max - x_min;
  const double full = static_cast<double>((1U << bits) - 1U);
  return static_cast<double>(u) * span / full + x_min;
}

double position_lsb_rad(const MotorRanges& r) { return 2.0 * r.position_max_rad / 65535.0; }
double position_wrap_period_rad(const MotorRanges& r) { return 65536.0 * position_lsb_rad(r); }

namespace {
std::uint8_t byte(std::uint32_t v) { return static_cast<std::uint8_t>(v & 0xFFU); }

// The reply's 16-bit position code as the firmware build produces it.
std::uint32_t reply_position_code(double x, const MotorRanges& r) {
  if (r.position_beyond_max == PositionBeyondRange::kSaturate || x != x) {
    return float_to_uint(x, -r.position_max_rad, r.position_max_rad, 16);
  }
  // Stock firmware: (int) of the unclamped value (truncation toward zero; a 32-bit int, so
  // bounded here where the firmware's conversion would overflow), low 16 bits sent.
  const double u = (x + r.position_max_rad) * 65535.0 / (2.0 * r.position_max_rad);
  const double bounded = std::clamp(u, -2147483648.0, 2147483647.0);
  return static_cast<std::uint32_t>(static_cast<std::int64_t>(bounded)) & 0xFFFFU;
}
}  // namespace

CanFrame encode_command(std::uint32_t can_id, const robot::MotorCommand& c, const MotorRanges& r) {
  const std::uint32_t p =
      float_to_uint(c.position_rad, -r.position_max_rad, r.position_max_rad, 16);
  const std::uint32_t v =
      float_to_uint(c.velocity_radps, -r.velocity_max_radps, r.velocity_max_radps, 12);
  const std::uint32_t kp = float_to_uint(c.kp_nm_per_rad, 0.0, r.kp_max_nm_per_rad, 12);
  const std::uint32_t kd = float_to_uint(c.kd_nm_s_per_rad, 0.0, r.kd_max_nm_s_per_rad, 12);
  const std::uint32_t t = float_to_uint(c.torque_ff_nm, -r.torque_max_nm, r.torque_max_nm, 12);
  CanFrame f;
  f.id = can_id;
  f.dlc = 8;
  f.data = {byte(p >> 8),
            byte(p),
            byte(v >> 4),
            byte(((v & 0xFU) << 4) | (kp >> 8)),
            byte(kp),
            byte(kd >> 4),
            byte(((kd & 0xFU) << 4) | (t >> 8)),
            byte(t)};
  return f;
}

bool decode_command(const CanFrame& f, const MotorRanges& r, robot::MotorCommand& out) {
  if (f.dlc != 8) return false;
  const auto& d = f.data;
  const std::uint32_t p = (std::uint32_t{d[0]} << 8) | d[1];
  const std::uint32_t v = (std::uint32_t{d[2]} << 4) | (std::uint32_t{d[3]} >> 4);
  const std::uint32_t kp = ((std::uint32_t{d[3]} & 0xFU) << 8) | d[4];
  const std::uint32_t kd = (std::uint32_t{d[5]} << 4) | (std::uint32_t{d[6]} >> 4);
  const std::uint32_t t = ((std::uint32_t{d[6]} & 0xFU) << 8) | d[7];
  out.position_rad = uint_to_float(p, -r.position_max_rad, r.position_max_rad, 16);
  out.velocity_radps = uint_to_float(v, -r.velocity_max_radps, r.velocity_max_radps, 12);
  out.kp_nm_per_rad = uint_to_float(kp, 0.0, r.kp_max_nm_per_rad, 12);
  out.kd_nm_s_per_rad = uint_to_float(kd, 0.0, r.kd_max_nm_s_per_rad, 12);
  out.torque_ff_nm = uint_to_float(t, -r.torque_max_nm, r.torque_max_nm, 12);
  return true;
}

CanFrame encode_special(std::uint32_t can_id, SpecialFrame kind) {
  CanFrame f;
  f.id = can_id;
  f.dlc = 8;
  f.data = {0xFF, 0xFF, 0xFF, 0xFF, 0xFF, 0xFF, 0xFF, static_cast<std::uint8_t>(kind)};
  return f;
}

bool is_special(const CanFrame& f, SpecialFrame& kind) {
  if (f.dlc != 8) return false;
  for (std::size_t i = 0; i < 7; ++i) {
    if (f.data[i] != 0xFF) return false;
  }
  if (f.data[7] < 0xFC || f.data[7] > 0xFE) return false;
  kind = static_cast<SpecialFrame>(f.data[7]);
  return true;
}

CanFrame encode_reply(std::uint32_t master_id, const MotorReply& m, const MotorRanges& r) {
  const std::uint32_t p = reply_position_code(m.position_rad, r);
  const std::uint32_t v =
      float_to_uint(m.velocity_radps, -r.velocity_max_radps, r.velocity_max_radps, 12);
  const std::uint32_t t = float_to_uint(m.torque_nm, -r.torque_max_nm, r.torque_max_nm, 12);
  CanFrame f;
  f.id = master_id;
  f.dlc = 6;
  f.data = {m.motor_id,
            byte(p >> 8),
            byte(p),
            byte(v >> 4),
            byte(((v & 0xFU) << 4) | (t >> 8)),
            byte(t),
            0,
            0};
  return f;
}

bool decode_reply(const CanFrame& f, const MotorRanges& r, MotorReply& out) {
  if (f.dlc < 6) return false;
  const auto& d = f.data;
  const std::uint32_t p = (std::uint32_t{d[1]} << 8) | d[2];
  const std::uint32_t v = (std::uint32_t{d[3]} << 4) | (std::uint32_t{d[4]} >> 4);
  const std::uint32_t t = ((std::uint32_t{d[4]} & 0xFU) << 8) | d[5];
  out.motor_id = d[0];
  out.position_rad = uint_to_float(p, -r.position_max_rad, r.position_max_rad, 16);
  out.velocity_radps = uint_to_float(v, -r.velocity_max_radps, r.velocity_max_radps, 12);
  out.torque_nm = uint_to_float(t, -r.torque_max_nm, r.torque_max_nm, 12);
  return true;
}

}  // namespace satyrr::robot_io
