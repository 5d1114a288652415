// The whole lock-step chain (simulated pilot -> HMI devices -> HmiLoop -> CDR -> transport
// -> RobotLoop over the frame-level robot -> RobotState back) over the paper's courses:
// what the harness must show (issue 18), each as a physical outcome of a run.
#include <gtest/gtest.h>

#include <filesystem>

#include "presets.hpp"
#include "satyrr/experiment/experiment_config_yaml.hpp"

namespace satyrr::experiment {
namespace {

const HarnessConfig& harness() {
  static const HarnessConfig h = load_harness_config(SATYRR_EXPERIMENTS_DIR "/harness.yaml");
  return h;
}

RunOutput run(PresetOptions o, std::uint64_t seed = 1, void (*tweak)(RunSpec&) = nullptr) {
  RunSpec s = single_combination(o, harness()).spec;
  s.seed = seed;
  s.keep_trace = false;
  if (tweak) tweak(s);
  return run_course(s);
}

std::string why(const RunOutput& r) {
  return std::string(to_string(r.result.failure)) + " CT " +
         std::to_string(r.result.completion_time_s) + " sim " + std::to_string(r.simulated_s) +
         " s";
}

TEST(
    ExperimentChain,
    when_the_straight_line_is_driven_with_each_input_and_mapping_expect_completion_without_failure) {
  for (const char* input : {"hmi", "joystick"}) {
    for (const char* mapping : {"velocity", "acceleration"}) {
      const RunOutput r = run({"straight", input, mapping, "a", 1.0});
      EXPECT_TRUE(r.result.success) << input << " " << mapping << ": " << why(r);
      EXPECT_GT(r.result.completion_time_s, 2.5)
          << input << " " << mapping << ": 4 m at <= 1.4 m/s from rest";
      EXPECT_LT(r.result.completion_time_s, 15.0) << input << " " << mapping;
      // The cap (1.4 m/s) holds the reference; the wheel overshoots it while the body
      // un-leans, and must stay below the motor's limit (30 rad/s x 0.06 m = 1.8 m/s).
      EXPECT_LT(r.result.max_speed_mps, 1.8)
          << input << " " << mapping << ": below the motor speed limit";
    }
  }
}

TEST(
    ExperimentChain,
    when_the_three_cone_weave_is_driven_with_the_joystick_expect_completion_with_every_cone_on_its_side) {
  for (const char* mapping : {"velocity", "acceleration"}) {
    const RunOutput r = run({"cone", "joystick", mapping, "a", 1.0});
    ASSERT_TRUE(r.result.success) << mapping << ": " << why(r);
    EXPECT_EQ(r.cone_sides[0], 1) << mapping << ": left of cone 1";
    EXPECT_EQ(r.cone_sides[1], -1) << mapping << ": right of cone 2";
    EXPECT_EQ(r.cone_sides[2], 1) << mapping << ": left of cone 3";
    EXPECT_GT(r.result.min_cone_clearance_m, 0.0);
    EXPECT_GT(r.result.path_length_m, 4.2) << "a weave is longer than the straight 4 m";
  }
}

TEST(ExperimentChain, when_the_pilot_steers_at_the_cones_expect_cone_contact) {
  const RunOutput r = run({"cone", "joystick", "velocity", "a", 1.0}, 1, [](RunSpec& s) {
    s.pilot.planner.gate_offset_m = 0.0;  // aims through the cones' centres
    s.pilot.variability = 0.0;
  });
  EXPECT_EQ(r.result.failure, Failure::kConeContact) << why(r);
}

TEST(ExperimentChain, when_the_weave_is_wider_than_the_lane_expect_region_exit) {
  const RunOutput r = run({"cone", "joystick", "velocity", "a", 1.0}, 1, [](RunSpec& s) {
    s.course.region_y_m[0] = -0.3;
    s.course.region_y_m[1] = 0.3;  // the gates lie 0.45 m beside the cones
  });
  EXPECT_EQ(r.result.failure, Failure::kRegionExit) << why(r);
}

TEST(ExperimentChain, when_the_robot_is_pushed_over_while_driving_expect_fall) {
  const RunOutput r = run({"straight", "hmi", "velocity", "a", 1.0}, 1, [](RunSpec& s) {
    s.push_force_n = 80.0;  // a strong shove from behind for 0.4 s, mid-course
    s.push_from_s = 5.0;
    s.push_until_s = 5.4;
  });
  EXPECT_EQ(r.result.failure, Failure::kFall) << why(r);
}

TEST(ExperimentChain,
     when_run_twice_with_the_same_seed_expect_the_same_ct_and_with_another_seed_a_different_one) {
  const PresetOptions o{"cone", "hmi", "acceleration", "a", 1.0};
  const RunOutput a = run(o, 42), b = run(o, 42), c = run(o, 43);
  ASSERT_TRUE(a.result.success) << why(a);
  EXPECT_EQ(a.result.completion_time_s, b.result.completion_time_s);
  EXPECT_EQ(a.result.path_length_m, b.result.path_length_m);
  EXPECT_EQ(a.simulated_s, b.simulated_s);
  EXPECT_NE(a.result.completion_time_s, c.result.completion_time_s);
}

// The velocity mapping's start asks for a speed step: the wheel rolls back to lean the body
// forward first. (The acceleration mapping's tilt reference ramps in slowly, to 1.5 deg at
// most: its roll-back is below a millimetre; the report gives the figure of every run.)
TEST(
    ExperimentChain,
    when_the_straight_line_starts_in_the_velocity_mapping_expect_the_robot_to_move_back_at_least_1_cm_first) {
  for (const char* input : {"hmi", "joystick"}) {
    const RunOutput r = run({"straight", input, "velocity", "a", 1.0});
    ASSERT_TRUE(r.result.success) << input << ": " << why(r);
    EXPECT_GE(r.result.initial_backward_m, 0.01) << input << ": non-minimum phase start";
  }
}

TEST(
    ExperimentChain,
    when_an_extra_lean_offset_is_composed_in_expect_the_pilot_to_lean_by_it_and_the_robot_to_respond) {
  // A constant forward offset while the pilot otherwise stands still before its start: the
  // robot is driven by the offset alone (velocity mapping: beyond the dead band it moves).
  RunSpec s = single_combination({"straight", "hmi", "velocity", "a", 1.0}, harness()).spec;
  s.keep_trace = true;
  s.pilot.start_delay_s = 1.5;  // the pilot's own plan starts late
  s.pilot.variability = 0.0;
  s.lean_offset = [](double t, const std::array<double, 2>&) {
    return t > 3.0 && t < 4.0 ? 0.05 : 0.0;
  };
  const RunOutput r = run_course(s);
  double lean_at_3_9 = 0.0, speed_at_4_2 = 0.0;
  for (const TraceRow& row : r.trace) {
    if (row.t_s <= 3.9) lean_at_3_9 = row.pilot_lean_m;
    if (row.t_s <= 4.2) speed_at_4_2 = row.speed_mps;
  }
  EXPECT_GT(lean_at_3_9, 0.03) << "the body leans toward the 5 cm offset";
  EXPECT_GT(speed_at_4_2, 0.1) << "the robot drives from the offset before the pilot's own start";
}

TEST(ExperimentChain,
     when_a_run_keeps_its_trace_expect_a_bag_with_the_wire_topics_and_a_csv_row_per_step) {
  RunSpec s = single_combination({"straight", "joystick", "velocity", "a", 1.0}, harness()).spec;
  s.keep_trace = true;
  const RunOutput r = run_course(s);
  ASSERT_TRUE(r.result.success) << why(r);
  ASSERT_FALSE(r.trace.empty());
  const std::string csv = trace_csv(r.trace);
  EXPECT_EQ(static_cast<std::size_t>(std::count(csv.begin(), csv.end(), '\n')), r.trace.size() + 1);
  const std::string dir = ::testing::TempDir() + "/experiment_trace.bag";
  std::filesystem::remove_all(dir);
  EXPECT_EQ(write_trace_bag(r, dir), "");
  EXPECT_TRUE(std::filesystem::exists(dir + "/metadata.yaml"));
}

}  // namespace
}  // namespace satyrr::experiment
