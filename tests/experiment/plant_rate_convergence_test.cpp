// The plant's integration rate chosen by convergence, not by habit: the balance controller
// (the agent's RobotLoop over ControllerCore, lock-step) drives the plant over a course-like
// 10 s trajectory (stand, accelerate to 1.3 m/s, weave with +-1.5 rad/s yaw rate, brake to a
// stop) at candidate rates; each trajectory is compared with the 20 kHz reference (the
// agents' default). The experiment harness's rate (deploy/experiments/harness.yaml,
// plant_integration_rate_hz) must be the lowest candidate whose course trajectory stays
// within 1 mm of it and whose push-over (ground contact) comes to rest at the same pitch
// (within 10 mrad); the table of every candidate is printed (the evidence for the choice).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <vector>

#include "satyrr/experiment/experiment_config_yaml.hpp"
#include "satyrr/robot/control/balance_controller.hpp"
#include "satyrr/robot/loop/controller_core.hpp"
#include "satyrr/robot/loop/robot_loop.hpp"
#include "satyrr/robot/sim/simulated_robot.hpp"

namespace satyrr::experiment {
namespace {

namespace sc = robot::control;

struct Pose {
  double x_m, y_m, pitch_rad;
};

// push_n > 0: stand, then a shove from behind at 3 s for 0.4 s that topples the robot onto
// its knees (the ground contact the judge's fall detection rests on).
std::vector<Pose> run_course_like(double rate_hz, double push_n = 0.0) {
  const sc::RobotModel model;
  const sc::ControlConfig cfg = sc::default_control_config(model);
  robot::sim::SimConfig sim_cfg = robot::sim::default_sim_config(model);
  sim_cfg.integration_rate_hz = rate_hz;
  robot::sim::SimulatedRobot sim(sim_cfg);
  robot::RobotLoop<robot::ControllerCore> loop(
      sim, robot::loop_period_from_seconds(cfg.loop_period_s), cfg);
  sim.motors().enable();
  sc::ReferenceCommand ref;
  ref.valid = true;
  std::vector<Pose> out;
  const auto steps = static_cast<int>(10.0 / cfg.loop_period_s);
  for (int i = 0; i < steps; ++i) {
    const double t = i * cfg.loop_period_s;
    if (push_n > 0.0) {
      sim.plant().set_external_body_force(t >= 3.0 && t < 3.4 ? push_n : 0.0);
      ref.setpoint.mode = TeleopMode::kStop;
      loop.core().set_reference(ref);
      loop.step(sim.now_mono_ns(), sim.now_mono_ns());
      const auto s = sim.truth();
      out.push_back({s.pos_x_m, s.pos_y_m, s.pitch_rad});
      continue;
    }
    ref.setpoint.mode = t < 1.0 ? TeleopMode::kStop : TeleopMode::kVelocity;
    ref.setpoint.forward_velocity_mps = t < 8.0 ? 1.3 : 0.0;
    ref.setpoint.yaw_rate_radps =
        t > 3.0 && t < 8.0 ? 1.5 * std::sin(2.0 * 3.14159265358979 * (t - 3.0) / 2.5) : 0.0;
    loop.core().set_reference(ref);
    loop.step(sim.now_mono_ns(), sim.now_mono_ns());
    const auto s = sim.truth();
    out.push_back({s.pos_x_m, s.pos_y_m, s.pitch_rad});
  }
  return out;
}

double max_position_error_m(const std::vector<Pose>& a, const std::vector<Pose>& ref) {
  double e = 0.0;
  for (std::size_t i = 0; i < a.size(); ++i)
    e = std::max(e, std::hypot(a[i].x_m - ref[i].x_m, a[i].y_m - ref[i].y_m));
  return e;
}

double max_pitch_error_rad(const std::vector<Pose>& a, const std::vector<Pose>& ref) {
  double e = 0.0;
  for (std::size_t i = 0; i < a.size(); ++i)
    e = std::max(e, std::abs(a[i].pitch_rad - ref[i].pitch_rad));
  return e;
}

TEST(
    PlantRateConvergence,
    when_candidate_rates_run_a_course_like_trajectory_expect_the_harness_rate_the_lowest_within_1_mm_of_20_khz) {
  const HarnessConfig harness = load_harness_config(SATYRR_EXPERIMENTS_DIR "/harness.yaml");
  const std::vector<Pose> ref = run_course_like(20000.0);
  const std::vector<Pose> fall_ref = run_course_like(20000.0, 150.0);
  ASSERT_GT(ref.back().x_m, 3.0) << "the trajectory drives";
  ASSERT_GT(std::abs(fall_ref.back().pitch_rad), 1.0) << "the shove topples it";
  std::printf(
      "plant integration rate vs the 20 kHz reference (10 s course-like run: within 1 mm; 6 s "
      "push-over onto the knees: rest pitch within 10 mrad):\n");
  double lowest_ok = 20000.0;
  for (const double rate : {10000.0, 5000.0, 2500.0, 1666.0, 833.0}) {
    const double course_err = max_position_error_m(run_course_like(rate), ref);
    const std::vector<Pose> fall = run_course_like(rate, 150.0);
    const double fall_err = max_position_error_m(fall, fall_ref);
    // A fall is sensitive to everything (the contact's bounce): what must converge is its
    // outcome, the robot lying at rest at the same pitch.
    const double rest_err = std::abs(fall.back().pitch_rad - fall_ref.back().pitch_rad);
    std::printf(
        "  %7.0f Hz (%2d substeps/tick): course %.4f mm; push-over max %.2f mm / %.1f mrad on the "
        "way, "
        "rest pitch off by %.2f mrad\n",
        rate, static_cast<int>(std::ceil(rate / 833.0 - 1e-9)), 1e3 * course_err, 1e3 * fall_err,
        1e3 * max_pitch_error_rad(fall, fall_ref), 1e3 * rest_err);
    if (course_err < 0.001 && rest_err < 0.01 && rate < lowest_ok) lowest_ok = rate;
  }
  const double err = max_position_error_m(run_course_like(harness.plant_integration_rate_hz), ref);
  std::printf(
      "lowest rate that passes both: %.0f Hz; harness (deploy/experiments/harness.yaml): %.0f Hz, "
      "course %.4f mm\n",
      lowest_ok, harness.plant_integration_rate_hz, 1e3 * err);
  EXPECT_LT(err, 0.001);
  EXPECT_EQ(harness.plant_integration_rate_hz, lowest_ok)
      << "the harness uses the lowest converged rate";
}

}  // namespace
}  // namespace satyrr::experiment
