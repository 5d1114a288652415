#include "satyrr/experiment/run_judge.hpp"

#include <cmath>

namespace satyrr::experiment {

const char* to_string(Failure f) noexcept {
  switch (f) {
    case Failure::kNone:
      return "none";
    case Failure::kFall:
      return "fall";
    case Failure::kConeContact:
      return "cone_contact";
    case Failure::kRegionExit:
      return "region_exit";
    case Failure::kWrongSide:
      return "wrong_side";
    case Failure::kTimeout:
      return "timeout";
    case Failure::kUnstableAfterLine:
      return "unstable_after_line";
  }
  return "?";
}

void RunJudge::fail(Failure f, double t_s) noexcept {
  s_.failure = f;
  s_.failure_t_s = t_s;
  s_.phase = RunPhase::kDone;
}

const JudgeState& RunJudge::step(const JudgeInput& in) noexcept {
  if (s_.phase == RunPhase::kDone) return s_;
  const bool settling = s_.phase == RunPhase::kSettling;
  if (in.fallen || (settling && std::abs(in.pitch_rad) > course_.unstable_pitch_rad)) {
    fail(settling ? Failure::kUnstableAfterLine : Failure::kFall, in.t_s);
    return s_;
  }
  if (!settling) {
    for (int i = 0; i < course_.cone_count; ++i) {
      const Cone& c = course_.cones[static_cast<std::size_t>(i)];
      const double clearance = std::hypot(in.x_m - c.x_m, in.y_m - c.y_m) -
                               (course_.cone_radius_m + course_.footprint_radius_m);
      s_.min_cone_clearance_m = std::min(s_.min_cone_clearance_m, clearance);
      if (clearance < 0.0) {
        fail(Failure::kConeContact, in.t_s);
        return s_;
      }
    }
  }
  if (in.x_m < course_.region_x_m[0] || in.x_m > course_.region_x_m[1] ||
      in.y_m < course_.region_y_m[0] || in.y_m > course_.region_y_m[1]) {
    fail(Failure::kRegionExit, in.t_s);
    return s_;
  }
  if (have_last_) {
    for (int i = 0; i < course_.cone_count; ++i) {
      const Cone& c = course_.cones[static_cast<std::size_t>(i)];
      auto& side = s_.passed_side[static_cast<std::size_t>(i)];
      if (side == 0 && last_.x_m < c.x_m && in.x_m >= c.x_m) {
        side = in.y_m > c.y_m ? 1 : -1;
        ++s_.cones_passed;
        if (c.pass_side != 0 && side != c.pass_side) {
          fail(Failure::kWrongSide, in.t_s);
          return s_;
        }
      }
    }
  }
  switch (s_.phase) {
    case RunPhase::kCountdown:
      if (in.t_s >= go_s_) s_.phase = RunPhase::kRunning;
      break;
    case RunPhase::kRunning:
      if (have_last_ && last_.x_m < course_.finish_x_m && in.x_m >= course_.finish_x_m) {
        const double a = (course_.finish_x_m - last_.x_m) / (in.x_m - last_.x_m);
        s_.completion_time_s = last_.t_s + a * (in.t_s - last_.t_s) - go_s_;
        s_.crossed = true;
        s_.phase = RunPhase::kSettling;
      } else if (in.t_s - go_s_ > course_.timeout_s) {
        fail(Failure::kTimeout, in.t_s);
        return s_;
      }
      break;
    case RunPhase::kSettling:
      if (in.t_s - go_s_ - s_.completion_time_s >= course_.settle_after_line_s)
        s_.phase = RunPhase::kDone;
      break;
    case RunPhase::kDone:
      break;
  }
  last_ = in;
  have_last_ = true;
  return s_;
}

}  // namespace satyrr::experiment
