// The MuJoCo plant under the agent's own loop (RobotLoop<RobotCore>: supervisor, estimator,
// LQR) over the configured frame-level devices (Mini Cheetah CAN frames, VN-100 packets),
// against the analytic plant on the same path: balancing in place, a 1 m/s drive, the MuJoCo
// step's convergence, and what only MuJoCo shows: the tyres slipping on a slippery floor.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "robot_core_sim_fixture.hpp"
#include "satyrr/robot/sim_mujoco/mujoco_plant.hpp"

namespace satyrr::robot::testing {
namespace {

constexpr double kDeg = M_PI / 180.0;
using safety::SafetyState;

// robot_model.yaml with `key: old` replaced (a model file for --set model_file=...).
std::string model_file_with(const std::vector<std::pair<std::string, std::string>>& edits,
                            const std::string& name) {
  std::ifstream in(SATYRR_ROBOT_MODEL_YAML);
  std::stringstream text;
  text << in.rdbuf();
  std::string s = text.str();
  for (const auto& [from, to] : edits) {
    const auto at = s.find(from);
    if (at == std::string::npos) throw std::logic_error("no " + from + " in robot_model.yaml");
    s.replace(at, from.size(), to);
  }
  const auto path = std::filesystem::temp_directory_path() / ("satyrr_mujoco_" + name + ".yaml");
  std::ofstream(path) << s;
  return path.string();
}

struct Sample {
  double t_s, x_m, pitch_rad, xd_mps, odometry_m, yaw_rad, pos_x_m, pos_y_m;
};

struct DriveRun {
  std::vector<Sample> trace;
  double max_abs_pitch_rad = 0.0;
  SafetyState end_state{};
  int body_impacts = 0;
  int mujoco_warnings = 0;
};

// Wheel odometry: the axle travel the wheels' turning says (no slip), x = r (psi + theta).
double odometry_m(const RobotCoreSim& sim) {
  const auto j = sim.plant().joint_states();
  const double psi =
      0.5 * (j[index(Motor::kWheelLeft)].position_rad + j[index(Motor::kWheelRight)].position_rad);
  return sim.plant().model().wheel_radius_m * (psi + sim.truth().pitch_rad);
}

// Stands 0.5 s, arms, drives at v_mps for drive_s, commands 0 for stop_s.
DriveRun drive(const std::vector<std::string>& overrides, double v_mps, double drive_s,
               double stop_s, double yaw_rate_radps = 0.0) {
  RobotCoreSim sim(SATYRR_ROBOT_YAML, overrides);
  DriveRun run;
  std::uint32_t seq = 0;
  auto record = [&] {
    const sim::PlantState p = sim.truth();
    run.trace.push_back({sim.plant().time_s(), p.x_m, p.pitch_rad, p.xd_mps, odometry_m(sim),
                         p.yaw_rad, p.pos_x_m, p.pos_y_m});
  };
  auto idle = velocity_command(7, ++seq, 0.0, false);
  for (int i = 0; i < 416; ++i) {
    idle.seq = ++seq;
    sim.step(&idle);
    record();
  }
  EXPECT_EQ(sim.state(), SafetyState::kBalancing) << safety::to_string(sim.out().safety.reason);
  for (int i = 0; i < 20; ++i) {
    auto press = velocity_command(7, ++seq, 0.0, true);
    sim.step(&press);
    record();
  }
  EXPECT_EQ(sim.state(), SafetyState::kTeleoperated) << safety::to_string(sim.out().safety.reason);
  const int drive_ticks = static_cast<int>(drive_s * 833),
            stop_ticks = static_cast<int>(stop_s * 833);
  for (int i = 0; i < drive_ticks + stop_ticks; ++i) {
    auto c = velocity_command(7, ++seq, i < drive_ticks ? v_mps : 0.0);
    c.setpoint.yaw_rate_radps = i < drive_ticks ? yaw_rate_radps : 0.0;
    sim.step(&c);
    record();
  }
  run.max_abs_pitch_rad = sim.max_abs_pitch_rad();
  run.end_state = sim.state();
  run.body_impacts = sim.plant().ground_impacts();
  if (const auto* m = dynamic_cast<const sim_mujoco::MujocoPlant*>(&sim.plant())) {
    run.mujoco_warnings = m->mujoco_warnings();
  }
  return run;
}

struct Difference {
  double max_x_m = 0.0, max_pitch_rad = 0.0, max_xd_mps = 0.0, max_yaw_rad = 0.0, max_pos_m = 0.0;
};
Difference compare(const DriveRun& a, const DriveRun& b) {
  Difference d;
  for (std::size_t i = 0; i < std::min(a.trace.size(), b.trace.size()); ++i) {
    d.max_x_m = std::max(d.max_x_m, std::abs(a.trace[i].x_m - b.trace[i].x_m));
    d.max_pitch_rad =
        std::max(d.max_pitch_rad, std::abs(a.trace[i].pitch_rad - b.trace[i].pitch_rad));
    d.max_xd_mps = std::max(d.max_xd_mps, std::abs(a.trace[i].xd_mps - b.trace[i].xd_mps));
    d.max_yaw_rad = std::max(d.max_yaw_rad, std::abs(a.trace[i].yaw_rad - b.trace[i].yaw_rad));
    d.max_pos_m = std::max(d.max_pos_m, std::hypot(a.trace[i].pos_x_m - b.trace[i].pos_x_m,
                                                   a.trace[i].pos_y_m - b.trace[i].pos_y_m));
  }
  return d;
}

const std::string kMujoco = "devices.sim_plant=mujoco";

// 10 s without commands: balancing, within 2 deg and 2 cm of the start, like the analytic.
TEST(MujocoClosedLoop,
     when_started_without_commands_expect_balancing_in_place_like_the_analytic_plant) {
  for (const bool mujoco : {false, true}) {
    RobotCoreSim sim(SATYRR_ROBOT_YAML,
                     mujoco ? std::vector<std::string>{kMujoco} : std::vector<std::string>{});
    ASSERT_STREQ(sim.plant().backend_name(), mujoco ? "mujoco" : "analytic");
    sim.run(10.0, nullptr);
    std::printf("%-8s after 10 s: |pitch| max %.3f deg, x %.4f m, xd %.4f m/s, height %.4f m\n",
                sim.plant().backend_name(), sim.max_abs_pitch_rad() / kDeg, sim.truth().x_m,
                sim.truth().xd_mps, sim.truth().height_m);
    EXPECT_EQ(sim.state(), SafetyState::kBalancing) << safety::to_string(sim.out().safety.reason);
    EXPECT_LT(sim.max_abs_pitch_rad(), 2 * kDeg);
    EXPECT_LT(std::abs(sim.truth().x_m), 0.02);
    EXPECT_LT(std::abs(sim.truth().xd_mps), 0.02);
    EXPECT_NEAR(sim.truth().height_m, sim.config().control.height.height_des_m, 0.005);
    EXPECT_EQ(sim.plant().ground_impacts(), 0);
  }
}

// 1 m/s for 4 s, then stop: MuJoCo tracks the analytic plant within 3 cm of position,
// 0.05 m/s of speed and 1 deg of pitch at every step (tolerances of this test).
TEST(MujocoClosedLoop, when_driven_at_1_mps_then_stopped_expect_the_analytic_trajectory) {
  const DriveRun analytic = drive({}, 1.0, 4.0, 3.0);
  const DriveRun mujoco = drive({kMujoco}, 1.0, 4.0, 3.0);
  const Difference d = compare(analytic, mujoco);
  std::printf(
      "end x analytic %.4f m, mujoco %.4f m; max |dx| %.4f m, |dxd| %.4f m/s, |dpitch| %.3f deg;"
      " max pitch %.2f / %.2f deg\n",
      analytic.trace.back().x_m, mujoco.trace.back().x_m, d.max_x_m, d.max_xd_mps,
      d.max_pitch_rad / kDeg, analytic.max_abs_pitch_rad / kDeg, mujoco.max_abs_pitch_rad / kDeg);
  EXPECT_EQ(mujoco.end_state, SafetyState::kTeleoperated);
  EXPECT_EQ(mujoco.body_impacts, 0);
  EXPECT_EQ(mujoco.mujoco_warnings, 0);
  EXPECT_LT(d.max_x_m, 0.03);
  EXPECT_LT(d.max_xd_mps, 0.05);
  EXPECT_LT(d.max_pitch_rad, 1.0 * kDeg);
}

// The MuJoCo step (sim.mujoco.timestep_s): 0.5 ms against 0.25 ms over the same drive: within
// 2 mm of position and 0.1 deg of pitch, so the default 0.5 ms is converged for this course.
TEST(MujocoClosedLoop, when_the_mujoco_step_halves_expect_the_same_drive_within_2_mm) {
  const DriveRun coarse = drive({kMujoco}, 1.0, 4.0, 3.0);
  const std::string fine_file =
      model_file_with({{"timestep_s: 0.0005", "timestep_s: 0.00025"}}, "fine");
  const DriveRun fine = drive({kMujoco, "model_file=" + fine_file}, 1.0, 4.0, 3.0);
  const Difference d = compare(coarse, fine);
  std::printf("0.5 ms vs 0.25 ms: max |dx| %.5f m, |dxd| %.5f m/s, |dpitch| %.4f deg\n", d.max_x_m,
              d.max_xd_mps, d.max_pitch_rad / kDeg);
  EXPECT_LT(d.max_x_m, 0.002);
  EXPECT_LT(d.max_pitch_rad, 0.1 * kDeg);
  // Coarser steps, for the record (the contact's time constant stays 4 ms >= 2 steps). A step
  // is at most one 833 Hz tick (1.2 ms): advance() takes ceil(tick / timestep_s) steps.
  for (const char* step : {"0.001", "0.002"}) {
    const std::string file = model_file_with(
        {{"timestep_s: 0.0005", std::string("timestep_s: ") + step}}, std::string("coarse") + step);
    const DriveRun coarser = drive({kMujoco, "model_file=" + file}, 1.0, 4.0, 3.0);
    const Difference c = compare(coarser, fine);
    std::printf(
        "%s s vs 0.25 ms: max |dx| %.5f m, |dxd| %.5f m/s, |dpitch| %.4f deg, warnings %d\n", step,
        c.max_x_m, c.max_xd_mps, c.max_pitch_rad / kDeg, coarser.mujoco_warnings);
  }
}

// Turning: 0.5 m/s at 0.8 rad/s for 3 s, then stop. Tolerances of this test: yaw within
// 0.05 rad and the planar position within 5 cm of the analytic plant's at every step.
TEST(MujocoClosedLoop, when_driven_in_a_turn_expect_the_analytic_yaw_and_path) {
  const DriveRun analytic = drive({}, 0.5, 3.0, 2.0, 0.8);
  const DriveRun mujoco = drive({kMujoco}, 0.5, 3.0, 2.0, 0.8);
  const Difference d = compare(analytic, mujoco);
  std::printf(
      "turn: end yaw analytic %.3f rad, mujoco %.3f rad; max |dyaw| %.4f rad, |dpos| %.4f m,"
      " |dx| %.4f m\n",
      analytic.trace.back().yaw_rad, mujoco.trace.back().yaw_rad, d.max_yaw_rad, d.max_pos_m,
      d.max_x_m);
  EXPECT_EQ(mujoco.end_state, SafetyState::kTeleoperated);
  EXPECT_LT(d.max_yaw_rad, 0.05);
  EXPECT_LT(d.max_pos_m, 0.05);
}

// What the analytic plant cannot show: on a slippery floor the tyres slip when the robot
// leans into a 1.4 m/s start and stop, and wheel odometry parts from the truth. On the
// default tyre (0.9) odometry stays within 5 mm; at 0.05 it is off by more than 5 cm.
TEST(MujocoClosedLoop, when_the_floor_is_slippery_expect_wheel_slip_odometry_off_the_truth) {
  const DriveRun grip = drive({kMujoco}, 1.4, 3.0, 3.0);
  const std::string icy_file =
      model_file_with({{"tyre_friction: 0.9", "tyre_friction: 0.05"}}, "icy");
  const DriveRun icy = drive({kMujoco, "model_file=" + icy_file}, 1.4, 3.0, 3.0);
  auto worst_odometry_error = [](const DriveRun& r) {
    double e = 0.0;
    for (const Sample& s : r.trace) e = std::max(e, std::abs(s.odometry_m - s.x_m));
    return e;
  };
  std::printf(
      "odometry - truth, max: tyre 0.9 %.4f m (end x %.3f m), tyre 0.05 %.4f m (end x %.3f m,"
      " odometry %.3f m, max pitch %.1f deg, %s)\n",
      worst_odometry_error(grip), grip.trace.back().x_m, worst_odometry_error(icy),
      icy.trace.back().x_m, icy.trace.back().odometry_m, icy.max_abs_pitch_rad / kDeg,
      safety::to_string(icy.end_state));
  EXPECT_LT(worst_odometry_error(grip), 0.005);
  EXPECT_GT(worst_odometry_error(icy), 0.05);
}

}  // namespace
}  // namespace satyrr::robot::testing
