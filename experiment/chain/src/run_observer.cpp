#include "run_observer.hpp"

#include <algorithm>
#include <cmath>

#include "trace_row.hpp"

namespace satyrr::experiment {

void PathTracker::step(const robot::sim::PlantState& truth,
                       const robot::control::StateEstimate& est, bool on_course,
                       RunResult& res) noexcept {
  if (have_prev_ && on_course) {
    res.path_length_m +=
        std::hypot(truth.pos_x_m - prev_truth_x_m_, truth.pos_y_m - prev_truth_y_m_);
    res.odometry_length_m += std::abs(est.x_m - prev_est_x_m_);
  }
  odo_x_m += (est.x_m - prev_est_x_m_) * std::cos(est.yaw_rad);
  odo_y_m += (est.x_m - prev_est_x_m_) * std::sin(est.yaw_rad);
  prev_truth_x_m_ = truth.pos_x_m;
  prev_truth_y_m_ = truth.pos_y_m;
  prev_est_x_m_ = est.x_m;
  have_prev_ = true;
}

RunObserver::RunObserver(const RunSpec& spec, const hmi::PilotProfile& profile,
                         double top_speed_mps)
    : spec_(spec),
      profile_(profile),
      top_speed_mps_(top_speed_mps),
      stand_only_(spec.stand_still_s > 0.0),
      wire_(spec.keep_trace) {
  out_.result.combination = spec.combination;
  out_.result.run = spec.run;
  out_.result.seed = spec.seed;
  if (spec.keep_trace) out_.trace.reserve(kTraceRowsReserved);
}

bool RunObserver::arms(double t_s, const robot::RobotStepOutput& robot) {
  if (armed() || robot.safety.state != robot::safety::SafetyState::kTeleoperated) return false;
  armed_s_ = t_s;
  out_.go_s = spec_.course.countdown_s;
  judge_.emplace(spec_.course, out_.go_s);
  return true;
}

// Top speed on the course (go to line; the brake after the line overshoots the wheel) and
// what bound it at that moment; the initial backward travel.
void RunObserver::track_course(const JudgeState& js, const ChainSample& s,
                               const robot::sim::PlantState& truth) noexcept {
  RunResult& res = out_.result;
  res.max_pitch_rad = std::max(res.max_pitch_rad, std::abs(truth.pitch_rad));
  if (js.phase == RunPhase::kRunning || js.phase == RunPhase::kSettling) {
    if (!left_start_) {
      x_at_go_m_ = truth.pos_x_m;
      left_start_ = true;
    }
    const double travel_m = truth.pos_x_m - x_at_go_m_;
    if (travel_m < kInitialBackwardWindowM)
      min_x_after_go_m_ = std::min(min_x_after_go_m_, travel_m);
  }
  if (!(js.phase == RunPhase::kRunning && std::abs(truth.xd_mps) > res.max_speed_mps)) return;
  res.max_speed_mps = std::abs(truth.xd_mps);
  const auto& ctl = s.robot.control;
  const bool mapping_bound =
      profile_.mapping == hmi::MappingMode::kVelocity
          ? std::abs(s.command.forward_velocity_mps) >=
                kAtLimitFraction * profile_.velocity.output_max
          : std::abs(s.command.tilt_des_rad) >= kAtLimitFraction * profile_.tilt.output_max;
  const bool cap_bound = ctl.reference.speed_capped ||
                         std::abs(ctl.reference.xd_mps) >= kAtLimitFraction * top_speed_mps_;
  res.speed_bound = cap_bound           ? SpeedBound::kCap
                    : ctl.speed_limited ? SpeedBound::kMotor
                    : mapping_bound     ? SpeedBound::kMapping
                                        : SpeedBound::kPilot;
}

bool RunObserver::observe(double t_s, double run_t_s, const ChainSample& s) {
  const robot::sim::PlantState truth = s.plant.state();
  const auto& est = s.robot.control.estimate;
  path_.step(truth, est, judge_ && judge_->state().phase == RunPhase::kRunning, out_.result);
  if (!judge_) {
    if (t_s <= kArmTimeoutS) return false;
    out_.result.failure = Failure::kTimeout;
    return true;
  }
  const bool fallen = s.robot.control.fallen || s.plant.ground_contact();
  const JudgeState& js =
      judge_->step({run_t_s, truth.pos_x_m, truth.pos_y_m, truth.pitch_rad, fallen});
  if (!stand_only_) track_course(js, s, truth);
  if (spec_.keep_trace) {
    out_.trace.push_back(trace_row(run_t_s, s, truth, path_.odo_x_m, path_.odo_y_m));
  }
  if (stand_only_ && run_t_s > kStandSettleFraction * spec_.stand_still_s) {
    stand_x_m_.push_back(est.x_m);
  }
  return stand_only_ ? run_t_s >= spec_.stand_still_s : judge_->done();
}

RunOutput RunObserver::finish(std::int64_t t_ns, const ChainLink& link, std::uint64_t states_sent) {
  RunResult& res = out_.result;
  out_.simulated_s = static_cast<double>(t_ns) * 1e-9;
  out_.commands_sent = link.commands.sent();
  out_.commands_lost = link.commands.lost();
  out_.states_sent = states_sent;
  if (judge_) {
    const JudgeState& js = judge_->state();
    res.success = judge_->succeeded();
    res.failure = js.failure;
    res.completion_time_s = js.completion_time_s;
    res.min_cone_clearance_m = js.min_cone_clearance_m;
    out_.cone_sides = js.passed_side;
  }
  res.initial_backward_m = left_start_ ? std::max(0.0, -min_x_after_go_m_) : 0.0;
  if (!stand_x_m_.empty()) {
    const auto [lo, hi] = std::minmax_element(stand_x_m_.begin(), stand_x_m_.end());
    out_.standing_amplitude_m = 0.5 * (*hi - *lo);  // half the peak-to-peak
  }
  wire_.move_into(out_);
  return std::move(out_);
}

}  // namespace satyrr::experiment
