#pragma once
// Judges one run of a course from the robot's true state, step by step (pure; time given).
//   countdown: [0, go_s) the pilot waits (a fall already fails the run);
//   running:   from go_s until the wheel axle crosses x = finish_x_m: CT = crossing - go_s
//              (linear interpolation between the two steps around the line);
//   settling:  settle_after_line_s after the line: a fall or |pitch| > unstable_pitch_rad
//              fails the run as kUnstableAfterLine, leaving the region as kRegionExit.
// Failure classes, in the order they are checked each step: fall, cone contact (the axle's
// centre closer than cone radius + footprint), region exit, passing a cone on the wrong side
// (when the course gives a side), timeout (CT above timeout_s). The first failure ends the run.
#include <array>
#include <cstdint>

#include "satyrr/experiment/course.hpp"

namespace satyrr::experiment {

enum class Failure : std::uint8_t {
  kNone = 0,
  kFall,
  kConeContact,
  kRegionExit,
  kWrongSide,
  kTimeout,
  kUnstableAfterLine,
};
inline constexpr int kFailureClasses = 7;
const char* to_string(Failure f) noexcept;

enum class RunPhase : std::uint8_t { kCountdown, kRunning, kSettling, kDone };

struct JudgeInput {
  double t_s = 0.0;  // since the run began (the countdown starts at 0)
  double x_m = 0.0, y_m = 0.0;
  double pitch_rad = 0.0;
  bool fallen = false;  // the controller's fall detector or the body on the ground
};

struct JudgeState {
  RunPhase phase = RunPhase::kCountdown;
  Failure failure = Failure::kNone;
  double failure_t_s = 0.0;
  double completion_time_s = 0.0;  // valid once the line was crossed
  bool crossed = false;
  int cones_passed = 0;
  std::array<int, kMaxCones> passed_side{};  // +1 left, -1 right, 0 not yet
  double min_cone_clearance_m = 1e9;         // axle centre to cone edge minus footprint
};

class RunJudge {
 public:
  RunJudge(const Course& course, double go_s) noexcept : course_(course), go_s_(go_s) {}
  const JudgeState& step(const JudgeInput& in) noexcept;
  const JudgeState& state() const noexcept { return s_; }
  bool done() const noexcept { return s_.phase == RunPhase::kDone; }
  bool succeeded() const noexcept { return done() && s_.failure == Failure::kNone && s_.crossed; }

 private:
  void fail(Failure f, double t_s) noexcept;
  Course course_;
  double go_s_;
  JudgeState s_{};
  bool have_last_ = false;
  JudgeInput last_{};
};

}  // namespace satyrr::experiment
