#pragma once
// The simulated pilot's mind (pure, seeded): what it sees of the robot and what it wants.
//   perception: the robot's pose and speed as the pilot sees them through the FPV goggles,
//               perception_delay_s old (video latency + visual reaction), with white noise;
//   predict:    that view extrapolated prediction_s ahead (speed and yaw rate as seen);
//   plan:       PathPlanner on the prediction -> desired speed and yaw rate; nothing before
//               the go signal (the countdown's end + start_delay_s), a stop after the line;
//   lean:       the caller turns the wish into a lean/twist (HMI) or stick deflection
//               (joystick) through the pilot's mapping (experiment_pilot.hpp), then
//               limit_and_perturb() clamps it to what the body (or hand) can do, adds the
//               motor noise and any extra lean offset (e.g. a balance reflex against a
//               rendered torso force, composed in from outside through set_lean_offset_m()).
// The body's own dynamics (reaction lag, neuromuscular bandwidth) are the simulated pilot's
// (hmi_sim::SimulatedPilot) for the HMI and a first-order hand lag for the joystick.
#include <array>
#include <cstdint>
#include <random>

#include "satyrr/common/config_fields.hpp"
#include "satyrr/common/range.hpp"
#include "satyrr/experiment/path_planner.hpp"

namespace satyrr::experiment {

struct PilotParams {
  // Perception (first-person view).
  double perception_delay_s = 0.25;
  double pose_noise_m = 0.01;
  double yaw_noise_rad = 0.01;
  // Anticipation: the pilot extrapolates what it sees this far ahead (its internal model of
  // its own delay and lag, as in McRuer's crossover model: a human closing a delayed loop
  // adds lead) along the seen speed and yaw rate before planning.
  double prediction_s = 0.3;
  // The start: the countdown is predictable, so the pilot does not react to its end through
  // the perception delay but starts start_delay_s after it (< 0: leans a little early).
  double start_delay_s = 0.2;
  // Planning.
  PlannerParams planner;
  double speed_gain_per_s = 1.5;  // acceleration mapping: desired accel = gain x speed error
  // Body (HMI) or hand (joystick).
  double max_lean_m = 0.13;     // |p_x| the pilot reaches at most
  double max_twist_rad = 0.35;  // |gamma_h| at most
  double lean_noise_m = 0.002;  // white, per 1 ms step (the body low-passes it)
  double twist_noise_rad = 0.005;
  double reaction_lag_s = 0.15;  // HMI body (hmi_sim::PilotBodyParams)
  double lean_bandwidth_hz = 1.2;
  double twist_bandwidth_hz = 1.5;
  double hand_lag_s = 0.05;  // joystick: first-order lag of the thumb
  // Run-to-run variability: each run draws factors uniform in [1 - v, 1 + v] (vary_for_run).
  double variability = 0.1;

  void validate() const;  // throws std::invalid_argument naming the field
};

// The field table of a pilot's section (harness.yaml pilots.<name>): each key once; the
// member initialisers are the defaults.
template <class V, fields::Of<PilotParams> C>
void visit_fields(V& v, C& c) {
  v.number("perception_delay_s", c.perception_delay_s, Range::closed(0.0, 1.5),
           "the pose the pilot sees is this old (video latency + visual reaction)");
  v.number("pose_noise_m", c.pose_noise_m, Range::closed(0.0, 0.5), "white noise on the seen pose");
  v.number("yaw_noise_rad", c.yaw_noise_rad, Range::closed(0.0, 0.5),
           "white noise on the seen heading");
  v.number("prediction_s", c.prediction_s, Range::closed(0.0, 2.0),
           "the seen pose extrapolated this far ahead before planning");
  v.number("start_delay_s", c.start_delay_s, Range::closed(-0.5, 2.0),
           "start after the countdown's end (< 0: leans a little early)");
  v.number("speed_gain_per_s", c.speed_gain_per_s, Range::closed(0.05, 20.0),
           "acceleration mapping: desired accel = gain x speed error");
  v.number("max_lean_m", c.max_lean_m, Range::closed(0.0, 1.0), "|p_x| the pilot reaches at most");
  v.number("max_twist_rad", c.max_twist_rad, Range::closed(0.0, 1.5), "|gamma_h| at most");
  v.number("lean_noise_m", c.lean_noise_m, Range::closed(0.0, 0.1),
           "white, per 1 ms step (the body low-passes it)");
  v.number("twist_noise_rad", c.twist_noise_rad, Range::closed(0.0, 0.5), "white, per 1 ms step");
  v.number("reaction_lag_s", c.reaction_lag_s, Range::closed(0.0, 1.0),
           "HMI body: neuromuscular lag (hmi_sim::PilotBodyParams)");
  v.number("lean_bandwidth_hz", c.lean_bandwidth_hz, Range::closed(0.1, 20.0),
           "HMI body: postural loop bandwidth");
  v.number("twist_bandwidth_hz", c.twist_bandwidth_hz, Range::closed(0.1, 20.0),
           "HMI body: twist loop bandwidth");
  v.number("hand_lag_s", c.hand_lag_s, Range::closed(0.0, 1.0),
           "joystick: first-order lag of the thumb");
  v.number("variability", c.variability, Range::closed(0.0, 0.5),
           "each run draws factors uniform in [1 - v, 1 + v]");
  v.section("planner", c.planner, "the pilot's plan through the course (path_planner.hpp)");
}

// The params of one run: delay, lateral acceleration, cruise speed (never above the
// given) and gate offset scaled by the run's draws (seeded), the start delay shifted by up
// to +-variability seconds; everything else as given.
PilotParams vary_for_run(const PilotParams& p, std::uint64_t seed);

struct SeenRobot {
  double t_s = 0.0;
  double x_m = 0.0, y_m = 0.0, yaw_rad = 0.0, speed_mps = 0.0, yaw_rate_radps = 0.0;
};

struct PilotWish {
  bool go = false;  // the countdown is over (and the pilot has seen it)
  bool past_line = false;
  double speed_mps = 0.0;       // desired robot speed
  double seen_speed_mps = 0.0;  // the robot's speed as seen
  double yaw_rate_radps = 0.0;  // desired yaw rate
  SeenRobot seen;
};

class PilotModel {
 public:
  PilotModel(const Course& course, const PilotParams& params, double go_s, std::uint64_t seed);
  // Each HMI step: what the robot truly is now; returns the wish from the delayed view.
  const PilotWish& step(const SeenRobot& truth) noexcept;
  // Clamp (lean, twist) to the body's limits, add motor noise and the extra lean offset.
  void limit_and_perturb(double& lean_m, double& twist_rad) noexcept;
  void set_lean_offset_m(double offset_m) noexcept { lean_offset_m_ = offset_m; }
  const PilotParams& params() const noexcept { return p_; }
  const PathPlanner& planner() const noexcept { return planner_; }

 private:
  static constexpr std::size_t kHistory = 2048;  // 2 s at 1 kHz
  PilotParams p_;
  PathPlanner planner_;
  double go_s_;
  std::mt19937_64 rng_;
  std::normal_distribution<double> unit_{0.0, 1.0};
  std::array<SeenRobot, kHistory> history_{};
  std::size_t head_ = 0, size_ = 0;
  PilotWish wish_{};
  double lean_offset_m_ = 0.0;
};

}  // namespace satyrr::experiment
