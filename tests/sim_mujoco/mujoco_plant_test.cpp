// The MuJoCo plant on its own (no controller): the same robot as the analytic plant where
// both apply (the unactuated fall's start, legs held at height), its MJCF in step with
// model/satyrr.xml, determinism, contacts, and no allocation in advance().
#include "satyrr/robot/sim_mujoco/mujoco_plant.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <fstream>
#include <sstream>

#include "satyrr/common/config_reader.hpp"
#include "satyrr/robot/control/robot_model_yaml.hpp"
#include "satyrr/robot/sim/analytic_plant.hpp"
#include "satyrr/robot/sim/sim_config_yaml.hpp"
#include "satyrr/robot/sim/simulated_robot.hpp"
#include "satyrr/robot/sim_mujoco/make_plant.hpp"
#include "satyrr/robot/sim_mujoco/mjcf.hpp"
#include "satyrr/testing/alloc_counter.h"

namespace satyrr::robot::sim_mujoco {
namespace {

sim::SimConfig deploy_sim_config() {
  auto root = config::ConfigSection::load_file(SATYRR_ROBOT_MODEL_YAML);
  const control::RobotModel model = control::parse_robot_model(root.section("model"));
  return sim::parse_sim_config(root.section("sim"), model);
}

// Legs held at the nominal height by a hip PD, wheels free (zero torque).
MotorSetCommand hold_legs(const control::RobotModel& m) {
  const double th1 = control::hip_angle_for_height_rad(m, m.nominal_height_m);
  MotorSetCommand cmd;
  for (const Motor hip : {Motor::kHipLeft, Motor::kHipRight}) {
    cmd.motors[index(hip)].position_rad = th1;
    cmd.motors[index(hip)].kp_nm_per_rad = 200.0;
    cmd.motors[index(hip)].kd_nm_s_per_rad = 2.0;
  }
  return cmd;
}

constexpr std::int64_t kTickNs = 1'200'480;  // 833 Hz

TEST(MujocoPlant, mjcf_in_the_tree_is_the_one_written_for_the_deploy_model) {
  const sim::SimConfig c = deploy_sim_config();
  const MujocoPlant plant(c);
  const std::string want = satyrr_mjcf(plant.model(), c);
  std::ifstream in(SATYRR_MJCF_FILE);
  std::stringstream file;
  file << in.rdbuf();
  EXPECT_EQ(file.str(), want) << "regenerate: build/bench/mujoco_plant_bench --print-mjcf > "
                                 "robot_agent/sim_mujoco/model/satyrr.xml";
}

TEST(MujocoPlant, make_plant_follows_the_backend) {
  sim::SimConfig c = deploy_sim_config();
  EXPECT_STREQ(make_plant(c)->backend_name(), "analytic");
  c.backend = sim::PlantBackend::kMujoco;
  EXPECT_STREQ(make_plant(c)->backend_name(), "mujoco");
  EXPECT_THROW(sim::SimulatedRobot{c}, std::invalid_argument) << "analytic only without make_plant";
  c.mujoco.timestep_s = 0.01;  // out of range
  EXPECT_THROW(MujocoPlant{c}, std::invalid_argument);
}

TEST(MujocoPlant, starts_standing_on_its_wheels_at_the_nominal_height) {
  const sim::SimConfig c = deploy_sim_config();
  MujocoPlant plant(c);
  const sim::PlantState s = plant.state();
  EXPECT_NEAR(s.height_m, c.plant.nominal_height_m, 1e-9);
  EXPECT_NEAR(s.pitch_rad, 0.0, 1e-12);
  EXPECT_NEAR(plant.joint_states()[index(Motor::kWheelLeft)].position_rad, 0.0, 1e-12);
  plant.set_motor_commands(hold_legs(plant.model()));
  for (int i = 0; i < 833; ++i) plant.advance(kTickNs);  // settles on the soft contact, legs' PD
  const auto n = plant.tyre_normal_force_n();
  const double weight_n = (c.plant.body_mass_kg + 2 * c.plant.wheel_mass_kg) * c.plant.gravity_mps2;
  std::printf("tyre normal forces %.2f %.2f N (weight %.2f N), warnings %d\n", n[0], n[1], weight_n,
              plant.mujoco_warnings());
  EXPECT_NEAR(n[0] + n[1], weight_n, 0.02 * weight_n);
  EXPECT_NEAR(plant.state().height_m, c.plant.nominal_height_m, 0.005) << "legs hold the height";
  EXPECT_FALSE(plant.ground_contact());
  EXPECT_EQ(plant.mujoco_warnings(), 0);
}

// Same start (3 deg forward, legs held, wheels free): the two plants agree until the body
// nears the floor. Tolerances: pitch within 5 % of the analytic's + 0.2 deg, wheel angle within
// 5 % + 0.01 rad, over the first 0.4 s (the pitch grows to ~28 deg). Then they part: the
// analytic plant's floor acts on the pitch only, MuJoCo's also pushes the knees (the legs
// swing under the hip PD), so the body lies flatter; the impact speeds agree within 25 %.
TEST(MujocoPlant,
     when_unactuated_from_forward_lean_expect_the_analytic_fall_then_lying_on_the_knees) {
  sim::SimConfig c = deploy_sim_config();
  c.initial_pitch_rad = 3.0 * M_PI / 180.0;
  sim::AnalyticPlant analytic(c);
  MujocoPlant mujoco(c);
  double worst_pitch_rad = 0.0, worst_wheel_rad = 0.0;
  for (int i = 0; i < 333; ++i) {
    for (sim::Plant* p : {static_cast<sim::Plant*>(&analytic), static_cast<sim::Plant*>(&mujoco)}) {
      p->set_motor_commands(hold_legs(p->model()));
      p->advance(kTickNs);
    }
    const double a = analytic.state().pitch_rad, m = mujoco.state().pitch_rad;
    worst_pitch_rad = std::max(worst_pitch_rad, std::abs(m - a) - 0.05 * std::abs(a));
    const double wa = analytic.joint_states()[index(Motor::kWheelLeft)].position_rad;
    const double wm = mujoco.joint_states()[index(Motor::kWheelLeft)].position_rad;
    worst_wheel_rad = std::max(worst_wheel_rad, std::abs(wm - wa) - 0.05 * std::abs(wa));
  }
  std::printf("at 0.4 s: pitch analytic %.2f deg, mujoco %.2f deg; wheel %.3f / %.3f rad\n",
              analytic.state().pitch_rad * 180 / M_PI, mujoco.state().pitch_rad * 180 / M_PI,
              analytic.joint_states()[index(Motor::kWheelLeft)].position_rad,
              mujoco.joint_states()[index(Motor::kWheelLeft)].position_rad);
  EXPECT_LT(worst_pitch_rad, 0.2 * M_PI / 180.0);
  EXPECT_LT(worst_wheel_rad, 0.01);
  EXPECT_LT(mujoco.joint_states()[index(Motor::kWheelLeft)].position_rad, -0.1) << "rolls back";
  for (int i = 0; i < 3 * 833; ++i) {
    for (sim::Plant* p : {static_cast<sim::Plant*>(&analytic), static_cast<sim::Plant*>(&mujoco)}) {
      p->set_motor_commands(hold_legs(p->model()));
      p->advance(kTickNs);
    }
  }
  std::printf("lying: analytic %.1f deg (impact %.2f m/s), mujoco %.1f deg (impact %.2f m/s)\n",
              analytic.state().pitch_rad * 180 / M_PI, analytic.peak_impact_speed_mps(),
              mujoco.state().pitch_rad * 180 / M_PI, mujoco.peak_impact_speed_mps());
  EXPECT_TRUE(mujoco.ground_contact());
  EXPECT_GE(mujoco.ground_impacts(), 1);
  EXPECT_GT(mujoco.state().pitch_rad, 60.0 * M_PI / 180.0);
  EXPECT_LT(mujoco.state().pitch_rad, 95.0 * M_PI / 180.0);
  EXPECT_LT(std::abs(mujoco.state().pitch_rate_radps), 0.05) << "at rest";
  EXPECT_NEAR(mujoco.peak_impact_speed_mps(), analytic.peak_impact_speed_mps(),
              0.25 * analytic.peak_impact_speed_mps());
}

void drive(sim::Plant& p, int ticks) {
  for (int i = 0; i < ticks; ++i) {
    MotorSetCommand cmd = hold_legs(p.model());
    const double t = p.time_s();
    cmd.motors[index(Motor::kWheelLeft)].torque_ff_nm = 0.3 * std::sin(7.0 * t);
    cmd.motors[index(Motor::kWheelRight)].torque_ff_nm = 0.2 * std::cos(5.0 * t);
    p.set_motor_commands(cmd);
    p.advance(kTickNs);
  }
}

TEST(MujocoPlant, same_inputs_give_bit_identical_runs_and_reset_restarts_them) {
  const sim::SimConfig c = deploy_sim_config();
  MujocoPlant a(c), b(c);
  drive(a, 400);
  drive(b, 400);
  const sim::PlantState sa = a.state(), sb = b.state();
  EXPECT_EQ(std::memcmp(&sa, &sb, sizeof sa), 0);
  b.reset(sim::PlantState{.hip_angle_rad = {0.6674, 0.6674}});
  a.reset(sim::PlantState{.hip_angle_rad = {0.6674, 0.6674}});
  drive(a, 200);
  drive(b, 200);
  EXPECT_EQ(a.state().x_m, b.state().x_m);
  EXPECT_EQ(a.state().yaw_rad, b.state().yaw_rad);
  EXPECT_EQ(a.time_ns(), 200 * kTickNs);
}

TEST(MujocoPlant, advance_allocates_nothing) {
  const sim::SimConfig c = deploy_sim_config();
  MujocoPlant plant(c);
  SatyrrAllocCounts before{}, after{};
  satyrr_alloc_counter_read(&before);
  for (int i = 0; i < 300; ++i) {
    satyrr_loop_step_begin();
    drive(plant, 1);
    (void)plant.state();
    (void)plant.tyre_slip_mps();
    satyrr_loop_step_end();
  }
  satyrr_alloc_counter_read(&after);
  EXPECT_EQ(after.step_allocations - before.step_allocations, 0u);
}

}  // namespace
}  // namespace satyrr::robot::sim_mujoco
