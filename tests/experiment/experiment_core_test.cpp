// The experiment harness's pure parts: the judge's failure classes and CT, the planner's
// path through the gates, the pilot's delayed view, the transport model, the results table,
// and the course files' validation.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <vector>

#include "satyrr/common/config_reader.hpp"
#include "satyrr/experiment/experiment_config_yaml.hpp"
#include "satyrr/experiment/path_planner.hpp"
#include "satyrr/experiment/pilot_model.hpp"
#include "satyrr/experiment/results.hpp"
#include "satyrr/experiment/run_judge.hpp"
#include "satyrr/experiment/transport_model.hpp"

namespace satyrr::experiment {
namespace {

Course weave() { return load_course(SATYRR_EXPERIMENTS_DIR "/three_cone_weave.yaml"); }
Course straight() { return load_course(SATYRR_EXPERIMENTS_DIR "/straight_line.yaml"); }

// Drives the judge along y = f(x) at 1 m/s from t = go, 1 ms steps, until done or t_max.
template <class F>
JudgeState drive(const Course& c, F&& y_of_x, double speed = 1.0, double t_max = 40.0,
                 double pitch = 0.0) {
  RunJudge j(c, 3.0);
  for (double t = 0.0; t < t_max && !j.done(); t += 0.001) {
    const double x = t < 3.0 ? 0.0 : std::min(speed * (t - 3.0), c.finish_x_m + 0.5);
    j.step({t, x, y_of_x(x), x > c.finish_x_m ? pitch : 0.0, false});
  }
  return j.state();
}

double weave_y(double x) {
  return 0.45 * std::sin(3.14159265358979 * (x - 0.5));
}  // left of 1, right of 2, left of 3

TEST(
    RunJudge,
    when_the_line_is_crossed_at_1_mps_expect_ct_4_s_from_the_end_of_the_countdown_and_success_after_settling) {
  RunJudge j(straight(), 3.0);
  double t = 0.0;
  for (; t < 20.0 && !j.done(); t += 0.001) j.step({t, t < 3.0 ? 0.0 : t - 3.0, 0.0, 0.0, false});
  EXPECT_TRUE(j.succeeded());
  EXPECT_NEAR(j.state().completion_time_s, 4.0, 1e-6);
  EXPECT_NEAR(t, 3.0 + 4.0 + 2.0, 0.01) << "done 2 s after the line";
}

TEST(RunJudge, when_the_weave_passes_each_cone_on_its_side_expect_success_and_the_sides_recorded) {
  const JudgeState s = drive(weave(), weave_y);
  EXPECT_EQ(s.failure, Failure::kNone);
  EXPECT_TRUE(s.crossed);
  EXPECT_EQ(s.cones_passed, 3);
  EXPECT_EQ(s.passed_side[0], 1);
  EXPECT_EQ(s.passed_side[1], -1);
  EXPECT_EQ(s.passed_side[2], 1);
}

TEST(RunJudge, when_the_path_runs_through_a_cone_expect_cone_contact) {
  EXPECT_EQ(drive(weave(), [](double) { return 0.0; }).failure, Failure::kConeContact);
  // Within cone radius + footprint (0.25 m) of the centre but not at it.
  EXPECT_EQ(drive(weave(), [](double) { return 0.24; }).failure, Failure::kConeContact);
}

TEST(RunJudge, when_the_path_leaves_the_lane_expect_region_exit) {
  EXPECT_EQ(drive(straight(), [](double x) { return 0.5 * x; }).failure, Failure::kRegionExit);
}

TEST(RunJudge, when_a_cone_is_passed_on_the_wrong_side_expect_wrong_side) {
  EXPECT_EQ(drive(weave(), [](double x) { return -weave_y(x); }).failure, Failure::kWrongSide);
}

TEST(RunJudge, when_the_robot_falls_expect_fall_and_after_the_line_unstable) {
  RunJudge j(straight(), 3.0);
  j.step({0.0, 0.0, 0.0, 0.0, false});
  j.step({3.5, 0.5, 0.0, 0.0, true});
  EXPECT_EQ(j.state().failure, Failure::kFall);
  EXPECT_EQ(drive(
                straight(), [](double) { return 0.0; }, 1.0, 40.0, 0.5)
                .failure,
            Failure::kUnstableAfterLine);
}

TEST(RunJudge, when_the_line_is_not_reached_within_the_timeout_expect_timeout) {
  EXPECT_EQ(drive(
                straight(), [](double) { return 0.0; }, 0.1)
                .failure,
            Failure::kTimeout);
}

TEST(PathPlanner,
     when_following_the_plan_kinematically_expect_every_cone_passed_on_its_side_without_contact) {
  const Course c = weave();
  PathPlanner p(c, PlannerParams{});
  RunJudge j(c, 0.0);
  PlannerPose pose;
  double t = 0.0;
  for (; t < 30.0 && !j.done(); t += 0.002) {
    const PlanOutput o = p.plan(pose);
    const double v = o.past_line ? 1.0 : o.speed_mps;
    pose.yaw_rad += o.yaw_rate_radps * 0.002;
    pose.x_m += v * std::cos(pose.yaw_rad) * 0.002;
    pose.y_m += v * std::sin(pose.yaw_rad) * 0.002;
    j.step({t, pose.x_m, pose.y_m, 0.0, false});
  }
  EXPECT_TRUE(j.succeeded()) << to_string(j.state().failure);
  EXPECT_GT(j.state().min_cone_clearance_m, 0.02);
}

TEST(PathPlanner, when_a_turn_lies_ahead_expect_the_speed_limited_by_the_lateral_acceleration) {
  PlannerParams pp;
  pp.cruise_speed_mps = 1.4;
  pp.lateral_accel_mps2 = 0.5;
  PathPlanner p(weave(), pp);
  EXPECT_LT(p.plan({0.0, 0.0, 0.0}).speed_mps, 1.0);
  PathPlanner q(straight(), pp);
  EXPECT_DOUBLE_EQ(q.plan({0.0, 0.0, 0.0}).speed_mps, 1.4);
  EXPECT_TRUE(q.plan({4.1, 0.0, 0.0}).past_line);
  EXPECT_EQ(q.plan({4.1, 0.0, 0.0}).speed_mps, 0.0) << "a stop after the line";
}

TEST(
    PilotModel,
    when_the_robot_moves_expect_the_pilot_to_see_it_perception_delay_late_and_go_start_delay_late) {
  PilotParams pp;
  pp.perception_delay_s = 0.2;
  pp.start_delay_s = 0.2;
  pp.pose_noise_m = 0.0;
  pp.yaw_noise_rad = 0.0;
  PilotModel m(straight(), pp, 1.0, 7);
  PilotWish w;
  for (int k = 0; k <= 1100; ++k) w = m.step({k * 0.001, k * 0.001, 0.0, 0.0, 1.0});
  EXPECT_NEAR(w.seen.x_m, 0.9, 0.0015) << "the pose 0.2 s old";
  EXPECT_FALSE(w.go) << "the countdown ends at 1.0 s, the pilot starts at 1.2 s";
  for (int k = 1101; k <= 1201; ++k) w = m.step({k * 0.001, k * 0.001, 0.0, 0.0, 1.0});
  EXPECT_TRUE(w.go);
}

TEST(PilotModel, when_limited_expect_lean_and_twist_clamped_and_the_extra_lean_offset_added) {
  PilotParams pp;
  pp.lean_noise_m = 0.0;
  pp.twist_noise_rad = 0.0;
  pp.max_lean_m = 0.1;
  pp.max_twist_rad = 0.3;
  PilotModel m(straight(), pp, 0.0, 1);
  double lean = 0.5, twist = -1.0;
  m.limit_and_perturb(lean, twist);
  EXPECT_EQ(lean, 0.1);
  EXPECT_EQ(twist, -0.3);
  m.set_lean_offset_m(-0.02);
  lean = 0.05;
  twist = 0.0;
  m.limit_and_perturb(lean, twist);
  EXPECT_NEAR(lean, 0.03, 1e-12);
}

TEST(PilotModel,
     when_varied_with_a_seed_expect_the_same_draws_for_the_same_seed_and_others_for_another) {
  const PilotParams p;
  EXPECT_EQ(vary_for_run(p, 5).perception_delay_s, vary_for_run(p, 5).perception_delay_s);
  EXPECT_NE(vary_for_run(p, 5).perception_delay_s, vary_for_run(p, 6).perception_delay_s);
}

TEST(TransportModel,
     when_sent_expect_delivery_after_the_delay_in_order_and_losses_at_the_configured_rate) {
  TransportParams tp;
  tp.delay_s = 0.002;
  tp.jitter_s = 0.0;
  TransportModel t(tp, 1);
  const std::uint8_t a[] = {1, 2, 3};
  ASSERT_TRUE(t.send(0, a));
  std::span<const std::uint8_t> got;
  EXPECT_FALSE(t.receive(1'999'999, got));
  ASSERT_TRUE(t.receive(2'000'000, got));
  EXPECT_EQ(got.size(), 3U);
  EXPECT_EQ(got[2], 3);
  tp.loss_probability = 0.2;
  TransportModel lossy(tp, 9);
  for (int i = 0; i < 10000; ++i) {
    lossy.send(i, a);
    while (lossy.receive(i, got)) {
    }
  }
  EXPECT_NEAR(static_cast<double>(lossy.lost()) / 10000.0, 0.2, 0.02);
  TransportModel again(tp, 9);
  for (int i = 0; i < 10000; ++i) {
    again.send(i, a);
    while (again.receive(i, got)) {
    }
  }
  EXPECT_EQ(again.lost(), lossy.lost()) << "seeded";
}

TEST(Results, when_summarised_expect_ct_statistics_over_successes_and_failures_by_class) {
  std::vector<RunResult> runs(4);
  for (auto& r : runs) r.combination = "c";
  runs[0].success = true;
  runs[0].completion_time_s = 6.0;
  runs[1].success = true;
  runs[1].completion_time_s = 8.0;
  runs[2].failure = Failure::kConeContact;
  runs[3].failure = Failure::kFall;
  const auto s = summarise(runs);
  ASSERT_EQ(s.size(), 1U);
  EXPECT_EQ(s[0].successes, 2);
  EXPECT_DOUBLE_EQ(s[0].ct_mean_s, 7.0);
  EXPECT_DOUBLE_EQ(s[0].ct_min_s, 6.0);
  EXPECT_DOUBLE_EQ(s[0].ct_max_s, 8.0);
  EXPECT_EQ(s[0].failures[static_cast<std::size_t>(Failure::kConeContact)], 1);
  EXPECT_NE(results_markdown(s).find("fall 1, cone_contact 1"), std::string::npos)
      << results_markdown(s);
  EXPECT_NE(results_csv(s).find("c,4,2,7.0000,6.0000,8.0000"), std::string::npos) << results_csv(s);
}

TEST(
    CourseConfig,
    when_a_course_file_has_an_unknown_key_or_a_cone_beyond_the_line_expect_an_error_naming_file_line_and_key) {
  const std::string path = ::testing::TempDir() + "/bad_course.yaml";
  std::ofstream(path) << "name: x\nfinish_x_m: 4.0\nconez: []\n";
  try {
    load_course(path);
    FAIL() << "accepted an unknown key";
  } catch (const config::ConfigError& e) {
    EXPECT_EQ(e.file(), path);
    EXPECT_EQ(e.line(), 3);
    EXPECT_NE(std::string(e.what()).find("conez"), std::string::npos) << e.what();
  }
  std::ofstream(path, std::ios::trunc)
      << "name: x\nfinish_x_m: 4.0\ncones:\n  - {x_m: 5.0, y_m: 0.0}\n";
  EXPECT_THROW(load_course(path), config::ConfigError);
}

TEST(HarnessConfig, when_the_plant_rate_is_below_the_convergence_bound_expect_an_error) {
  const std::string path = ::testing::TempDir() + "/bad_harness.yaml";
  std::ofstream(path) << "plant_integration_rate_hz: 500\npilots: {pilot_a_hmi: {}, "
                         "pilot_a_joystick: {}, pilot_b_hmi: {}}\n";
  EXPECT_THROW(load_harness_config(path), config::ConfigError);
  const HarnessConfig h = load_harness_config(SATYRR_EXPERIMENTS_DIR "/harness.yaml");
  EXPECT_GE(h.plant_integration_rate_hz, 833.0);
}

}  // namespace
}  // namespace satyrr::experiment
