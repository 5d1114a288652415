#pragma once
// The run's observer: when the robot is armed (the countdown starts), the RunJudge over the
// true pose, the results the judge does not give (path and odometry lengths, top speed and
// what bound it, largest pitch, initial backward travel, standing oscillation), the trace
// rows and the wire messages; at the end, the RunOutput.
#include <cstdint>
#include <limits>
#include <optional>
#include <vector>

#include "chain_link.hpp"
#include "chain_sample.hpp"
#include "satyrr/experiment/experiment_run.hpp"
#include "satyrr/experiment/run_judge.hpp"
#include "wire_log.hpp"

namespace satyrr::experiment {

// Robot-step rows a course's trace holds without growing (about 48 s at 833 Hz).
inline constexpr std::size_t kTraceRowsReserved = 40000;
// Harness time the robot has to become teleoperated (auto_arm) before the run times out.
inline constexpr double kArmTimeoutS = 10.0;
// Travel after the go signal within which a backward move counts as the initial one.
inline constexpr double kInitialBackwardWindowM = 0.2;
// A command or reference at this fraction of its limit is bound by that limit.
inline constexpr double kAtLimitFraction = 0.98;
// Stand-still runs: the first part of the run the standing amplitude leaves out (settling).
inline constexpr double kStandSettleFraction = 0.4;

// Wheel odometry (the robot's estimate of its path) beside the true path.
struct PathTracker {
  // `on_course`: between the go signal and the line (the lengths count).
  void step(const robot::sim::PlantState& truth, const robot::control::StateEstimate& est,
            bool on_course, RunResult& res) noexcept;
  double odo_x_m = 0.0, odo_y_m = 0.0;

 private:
  bool have_prev_ = false;
  double prev_truth_x_m_ = 0.0, prev_truth_y_m_ = 0.0, prev_est_x_m_ = 0.0;
};

class RunObserver {
 public:
  // `spec` outlives the observer; `profile`: the pilot's (its mapping's limits bind the speed).
  RunObserver(const RunSpec& spec, const hmi::PilotProfile& profile, double top_speed_mps);

  bool armed() const noexcept { return armed_s_ >= 0.0; }
  // Run time of harness time `t_s`: 0 at the start of the countdown (0 before).
  double run_time_s(double t_s) const noexcept { return armed() ? t_s - armed_s_ : 0.0; }
  double go_s() const noexcept { return out_.go_s; }
  WireLog& wire() noexcept { return wire_; }

  // After each robot step: true at the step the robot is first teleoperated (the countdown
  // starts now, the go signal at go_s()).
  bool arms(double t_s, const robot::RobotStepOutput& robot);
  // After each robot step (`run_t_s` as the step was given it): true once the run is over
  // (judged, stood still long enough, or never armed in time).
  bool observe(double t_s, double run_t_s, const ChainSample& s);
  // The run's output; `t_ns` the harness time simulated.
  RunOutput finish(std::int64_t t_ns, const ChainLink& link, std::uint64_t states_sent);

 private:
  void track_course(const JudgeState& js, const ChainSample& s,
                    const robot::sim::PlantState& truth) noexcept;

  const RunSpec& spec_;
  const hmi::PilotProfile& profile_;
  const double top_speed_mps_;
  const bool stand_only_;
  RunOutput out_;
  WireLog wire_;
  std::optional<RunJudge> judge_;
  double armed_s_ = -1.0;
  PathTracker path_;
  bool left_start_ = false;
  double x_at_go_m_ = 0.0;
  double min_x_after_go_m_ = std::numeric_limits<double>::infinity();
  std::vector<double> stand_x_m_;
};

}  // namespace satyrr::experiment
