#pragma once
// A motor's position over any distance from a reply stream limited to +-P_MAX (12.5 rad
// with the stock firmware: 0.75 m of wheel travel on a 0.06 m wheel). Motor side (before
// direction and offset), one tracker per motor, fed with every decoded reply in arrival
// order (a missed reply is simply not fed). How the reply behaves beyond the range is the
// firmware build's (MotorRanges::position_beyond_max, mini_cheetah_codec.hpp):
//
//   kWrap (multi-turn tracking): the reported value r is the true position modulo the wrap
//     period W = 65536 codes. The tracked position is r + k W with k the integer that puts it
//     nearest the prediction  last + v_mean dt  (v_mean: mean of the two replies' velocities,
//     dt: between their stamps). Exact to the encoder (k is an integer); the velocity only
//     picks the turn, so a missed reply (or several) costs nothing while the prediction error
//     stays below W / 2: at the velocity range's 65 rad/s that is 0.19 s of lost replies,
//     far beyond fault_after_missed.
//   kSaturate (velocity integration anchored to the encoder): inside the range the tracked
//     position is the reported one. At the rail (code 65535 = +P_MAX, code 0 = -P_MAX) it
//     integrates the reported velocity (trapezoid over the reply stamps, the velocity taken
//     at the middle of its 12-bit code step: the firmware truncates) and never lies inside
//     the range; back inside it re-anchors to the encoder (the step is kept in
//     last_reanchor_step_rad).
//
// A reply stream the configured behaviour cannot produce sets `mismatch` (latched until
// reset): in kWrap, replies at the rail on 3 consecutive replies while the velocity says the
// motor moved more than 2 codes each time (a saturating build); in kSaturate, a step between
// two replies inside the range larger than P_MAX against the prediction (a wrapping build).
// The motor manager reports it as kMotorFaultBadReply.
// Pure, no allocation, noexcept; time comes in as the reply stamps.
#include <cstdint>

#include "satyrr/robot_io/mini_cheetah_codec.hpp"

namespace satyrr::robot_io {

struct PositionTrackerState {
  bool started = false;
  double position_rad = 0.0;       // tracked (continuous)
  double reported_rad = 0.0;       // last reported
  double velocity_radps = 0.0;     // last reported
  std::int64_t stamp_ns = 0;       // of the last reply
  std::int64_t turns = 0;          // kWrap: k of the last reply
  std::uint64_t wraps = 0;         // kWrap: boundary crossings seen (either way)
  bool at_rail = false;            // kSaturate: last reply at +-P_MAX
  std::uint64_t rail_replies = 0;  // kSaturate: replies integrated at the rail
  std::uint64_t rail_exits = 0;    // kSaturate: re-anchorings
  double last_reanchor_step_rad = 0.0;
  int rail_run = 0;       // kWrap: consecutive moving replies at the rail
  bool mismatch = false;  // stream contradicts position_beyond_max (latched)
};

// Feeds one reply; returns the tracked position (also in s.position_rad). The first reply
// after a reset is taken as it is (the firmware's position is within +-P_MAX at power-up
// and after set-zero).
double track_position(PositionTrackerState& s, const MotorRanges& ranges, double reported_rad,
                      double velocity_radps, std::int64_t stamp_ns) noexcept;

}  // namespace satyrr::robot_io
