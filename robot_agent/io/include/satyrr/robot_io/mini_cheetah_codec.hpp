#pragma once
// Mini Cheetah actuator CAN protocol (bgkatz motorcontrol firmware), 1 Mbit/s, 11-bit ids.
//
// Command, 8 bytes, sent to the motor's CAN id (bit 0 = LSB of each quantity):
//   0: p[15:8]   1: p[7:0]   2: v[11:4]   3: v[3:0] | kp[11:8]   4: kp[7:0]
//   5: kd[11:4]  6: kd[3:0] | t[11:8]     7: t[7:0]
// Reply, 6 bytes, sent by the motor to the master id, byte 0 names the motor:
//   0: motor id  1: p[15:8]  2: p[7:0]  3: v[11:4]  4: v[3:0] | t[11:8]  5: t[7:0]
// Quantisation, as in the firmware (truncating):
//   u = (int)((x - x_min) * (2^bits - 1) / (x_max - x_min)),  x clamped to [x_min, x_max]
//   x = u * (x_max - x_min) / (2^bits - 1) + x_min
// Special frames (8 bytes to the motor id): FF FF FF FF FF FF FF FC enter motor mode,
// ... FD exit motor mode, ... FE set the current position to zero. The firmware answers
// every frame addressed to it with a reply.
// Ranges differ between firmware builds, so every motor carries its own MotorRanges.
// Beyond +-P_MAX the reply position depends on the build too (position_beyond_max):
//   kWrap:     the stock float_to_uint, (int)((x - x_min) * 65535 / span) without a clamp,
//              of which the reply keeps the low 16 bits: the reported value wraps with a
//              period of 65536 codes = 65536 / 65535 x 2 P_MAX (25.0004 rad for 12.5);
//   kSaturate: a build whose float_to_uint clamps: the reply sits at +-P_MAX (code 65535 or 0).
// The master side decodes both the same way; position_tracker.hpp turns either reply
// stream into a continuous position.
#include <cstdint>

#include "satyrr/robot/motor_set.hpp"
#include "satyrr/robot_io/can_frame.hpp"

namespace satyrr::robot_io {

enum class PositionBeyondRange : std::uint8_t { kWrap, kSaturate };

struct MotorRanges {
  double position_max_rad = 12.5;                                        // P in [-max, +max]
  double velocity_max_radps = 65.0;                                      // V in [-max, +max]
  double kp_max_nm_per_rad = 500.0;                                      // KP in [0, max]
  double kd_max_nm_s_per_rad = 5.0;                                      // KD in [0, max]
  double torque_max_nm = 18.0;                                           // T in [-max, +max]
  PositionBeyondRange position_beyond_max = PositionBeyondRange::kWrap;  // the stock firmware's
};

// One position code step (2 P_MAX / 65535) and the wrap period (65536 steps) of a range.
double position_lsb_rad(const MotorRanges& ranges);
double position_wrap_period_rad(const MotorRanges& ranges);

enum class SpecialFrame : std::uint8_t {
  kEnterMotorMode = 0xFC,
  kExitMotorMode = 0xFD,
  kSetZero = 0xFE
};

struct MotorReply {
  std::uint8_t motor_id = 0;
  double position_rad = 0.0;
  double velocity_radps = 0.0;
  double torque_nm = 0.0;
};

// Quantisation helpers (exposed for tests). x is clamped to [x_min, x_max] first.
std::uint32_t float_to_uint(double x, double x_min, double x_max, int bits);
double uint_to_float(std::uint32_t u, double x_min, double x_max, int bits);

// Clamps every field to the motor's ranges, then packs.
CanFrame encode_command(std::uint32_t can_id, const robot::MotorCommand& command,
                        const MotorRanges& ranges);
// Inverse of encode_command (the simulated firmware uses it). False on dlc != 8.
bool decode_command(const CanFrame& frame, const MotorRanges& ranges, robot::MotorCommand& out);

CanFrame encode_special(std::uint32_t can_id, SpecialFrame kind);
// True, with `kind` set, when the frame is one of the three special frames.
bool is_special(const CanFrame& frame, SpecialFrame& kind);

// Packs as the firmware does: velocity and torque clamped; position clamped (kSaturate) or
// wrapped (kWrap, the stock firmware's unclamped conversion truncated to 16 bits).
CanFrame encode_reply(std::uint32_t master_id, const MotorReply& reply, const MotorRanges& ranges);
// False on dlc < 6.
bool decode_reply(const CanFrame& frame, const MotorRanges& ranges, MotorReply& out);

}  // namespace satyrr::robot_io
