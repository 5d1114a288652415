#pragma once
// One run's figures and the results table in the paper's form (Fig. 11: mean, min and max CT
// over the successful runs of a combination, with the failed runs counted by class).
// Pure: strings out, the caller writes them.
#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "satyrr/experiment/run_judge.hpp"

namespace satyrr::experiment {

// What bound the robot's top speed in a run (at the moment of its maximum speed).
enum class SpeedBound : std::uint8_t {
  kPilot = 0,  // none: the pilot asked for no more
  kMapping,    // the mapping's output limit (velocity: xdot_max; acceleration: tilt max)
  kCap,        // the robot's speed cap (control.reference.top_speed_mps)
  kMotor,      // the motors' torque-speed curve (wheel speed beyond the torque knee)
};
const char* to_string(SpeedBound b) noexcept;

struct RunResult {
  std::string combination;  // e.g. "hmi-acceleration-straight"
  int run = 0;
  std::uint64_t seed = 0;
  bool success = false;
  Failure failure = Failure::kNone;
  double completion_time_s = 0.0;  // valid on success
  double path_length_m = 0.0;      // true (plant), start to line
  double odometry_length_m = 0.0;  // the robot's wheel odometry (mean wheel travel), start to line
  double max_speed_mps = 0.0;
  double max_pitch_rad = 0.0;  // |pitch|, whole run
  double min_cone_clearance_m = 0.0;
  double initial_backward_m =
      0.0;  // largest backward travel before moving forward (non-minimum phase)
  SpeedBound speed_bound = SpeedBound::kPilot;
  std::string trace_file;  // the run's bag (empty: none)
};

struct CombinationSummary {
  std::string combination;
  int runs = 0;
  int successes = 0;
  double ct_mean_s = 0.0, ct_min_s = 0.0, ct_max_s = 0.0;
  double path_mean_m = 0.0, odometry_mean_m = 0.0;
  double max_speed_mps = 0.0, max_pitch_rad = 0.0;
  std::array<int, kFailureClasses> failures{};
  std::array<int, 4> speed_bounds{};  // by SpeedBound, over the successful runs
};

// One summary per combination, in the order of first appearance.
std::vector<CombinationSummary> summarise(const std::vector<RunResult>& runs);
// The results table (Markdown, one row per combination) and its CSV twin.
std::string results_markdown(const std::vector<CombinationSummary>& s);
std::string results_csv(const std::vector<CombinationSummary>& s);
// Every run, one CSV row each.
std::string runs_csv(const std::vector<RunResult>& runs);

}  // namespace satyrr::experiment
