#include "satyrr/robot_io/vn100_sample_check.hpp"

#include <cmath>
#include <numbers>

namespace satyrr::robot_io {
namespace {

bool all_finite(const std::array<float, 3>& v) noexcept {
  return std::isfinite(v[0]) && std::isfinite(v[1]) && std::isfinite(v[2]);
}
bool all_within(const std::array<float, 3>& v, double bound) noexcept {
  for (const float x : v) {
    if (!(std::abs(static_cast<double>(x)) <= bound)) return false;
  }
  return true;
}

}  // namespace

Vn100Verdict Vn100SampleCheck::judge(const Vn100Packet& p) noexcept {
  // The clock first, so that a frozen run is tracked over every packet whatever its values.
  bool frozen = false;
  if (p.fields & kVn100TimeStartup) {
    if (have_time_ && p.time_startup_ns <= last_time_ns_) {
      ++frozen_run_;
    } else {
      frozen_run_ = 0;
    }
    have_time_ = true;
    last_time_ns_ = p.time_startup_ns;
    frozen = frozen_run_ >= config_.frozen_time_after_samples;
  }
  const bool ypr = (p.fields & kVn100YawPitchRoll) != 0;
  const bool rate = (p.fields & kVn100AngularRate) != 0;
  const bool accel = (p.fields & kVn100Accel) != 0;
  if ((ypr && !all_finite(p.yaw_pitch_roll_deg)) || (rate && !all_finite(p.angular_rate_radps)) ||
      (accel && !all_finite(p.accel_mps2))) {
    return Vn100Verdict::kNonFinite;
  }
  const double max_angle_deg = config_.max_angle_rad * 180.0 / std::numbers::pi;
  if ((ypr && !all_within(p.yaw_pitch_roll_deg, max_angle_deg)) ||
      (rate && !all_within(p.angular_rate_radps, config_.max_rate_radps)) ||
      (accel && !all_within(p.accel_mps2, config_.max_accel_mps2))) {
    return Vn100Verdict::kOutOfRange;
  }
  return frozen ? Vn100Verdict::kFrozenTime : Vn100Verdict::kAccepted;
}

Vn100Verdict Vn100SampleCheck::check(const Vn100Packet& p) noexcept {
  const Vn100Verdict v = judge(p);
  switch (v) {
    case Vn100Verdict::kAccepted:
      ++stats_.accepted;
      break;
    case Vn100Verdict::kNonFinite:
      ++stats_.non_finite;
      break;
    case Vn100Verdict::kOutOfRange:
      ++stats_.out_of_range;
      break;
    case Vn100Verdict::kFrozenTime:
      ++stats_.frozen_time;
      break;
  }
  return v;
}

const char* to_string(Vn100Verdict v) noexcept {
  switch (v) {
    case Vn100Verdict::kAccepted:
      return "accepted";
    case Vn100Verdict::kNonFinite:
      return "non-finite value";
    case Vn100Verdict::kOutOfRange:
      return "value out of range";
    case Vn100Verdict::kFrozenTime:
      return "TimeStartup not advancing";
  }
  return "?";
}

}  // namespace satyrr::robot_io
