#include "satyrr/robot_io/position_tracker.hpp"

#include <algorithm>
#include <cmath>

namespace satyrr::robot_io {

namespace {
constexpr int kWrapMismatchReplies = 3;
constexpr double kWrapMismatchMinCodes = 2.0;

void track_wrapping(PositionTrackerState& s, const MotorRanges& r, double reported_rad,
                    double predicted_rad, double moved_rad, bool at_rail) noexcept {
  const double period = position_wrap_period_rad(r);
  const auto k = static_cast<std::int64_t>(std::llround((predicted_rad - reported_rad) / period));
  const std::int64_t crossed = k - s.turns;
  s.wraps += static_cast<std::uint64_t>(crossed < 0 ? -crossed : crossed);
  s.turns = k;
  s.position_rad = reported_rad + static_cast<double>(k) * period;
  // A wrapping build never repeats a rail code while the motor moves by more than 2 codes.
  const bool stuck = at_rail && s.at_rail && reported_rad == s.reported_rad &&
                     std::abs(moved_rad) > kWrapMismatchMinCodes * position_lsb_rad(r);
  s.rail_run = stuck ? s.rail_run + 1 : 0;
  if (s.rail_run >= kWrapMismatchReplies) s.mismatch = true;
}

void track_saturating(PositionTrackerState& s, const MotorRanges& r, double reported_rad,
                      double predicted_rad, bool at_rail) noexcept {
  // A saturating build's reply is the prediction clamped to the range, give or take the
  // integration's drift; a jump across half the range is a wrap.
  const double expected = std::clamp(predicted_rad, -r.position_max_rad, r.position_max_rad);
  if (std::abs(reported_rad - expected) > r.position_max_rad) s.mismatch = true;
  if (at_rail) {
    // Beyond the range: integrate, never inside it.
    s.position_rad = reported_rad > 0.0 ? std::max(predicted_rad, reported_rad)
                                        : std::min(predicted_rad, reported_rad);
    ++s.rail_replies;
    return;
  }
  if (s.at_rail) {
    ++s.rail_exits;
    s.last_reanchor_step_rad = reported_rad - predicted_rad;
  }
  s.position_rad = reported_rad;
}
}  // namespace

double track_position(PositionTrackerState& s, const MotorRanges& r, double reported_rad,
                      double velocity_radps, std::int64_t stamp_ns) noexcept {
  const double lsb = position_lsb_rad(r);
  const double rail = r.position_max_rad - 0.5 * lsb;
  const bool at_rail = reported_rad >= rail || reported_rad <= -rail;
  // The firmware truncates: a decoded velocity is the bottom of its code step.
  const double v_step = 2.0 * r.velocity_max_radps / 4095.0;
  const double v_mid = velocity_radps + 0.5 * v_step;
  if (!s.started) {
    s = PositionTrackerState{};
    s.started = true;
    s.position_rad = reported_rad;
    s.reported_rad = reported_rad;
    s.velocity_radps = v_mid;
    s.stamp_ns = stamp_ns;
    s.at_rail = at_rail;
    return s.position_rad;
  }
  const double dt_s =
      stamp_ns > s.stamp_ns ? static_cast<double>(stamp_ns - s.stamp_ns) * 1e-9 : 0.0;
  const double moved_rad = 0.5 * (s.velocity_radps + v_mid) * dt_s;
  const double predicted = s.position_rad + moved_rad;

  if (r.position_beyond_max == PositionBeyondRange::kWrap) {
    track_wrapping(s, r, reported_rad, predicted, moved_rad, at_rail);
  } else {
    track_saturating(s, r, reported_rad, predicted, at_rail);
  }
  s.reported_rad = reported_rad;
  s.velocity_radps = v_mid;
  s.stamp_ns = stamp_ns;
  s.at_rail = at_rail;
  return s.position_rad;
}

}  // namespace satyrr::robot_io
