// The plant and its direct backends on their own (label sim).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <stdexcept>

#include "satyrr/common/config_reader.hpp"
#include "satyrr/robot/control/robot_model_yaml.hpp"
#include "satyrr/robot/sim/analytic_plant.hpp"
#include "satyrr/robot/sim/sim_config_yaml.hpp"
#include "satyrr/robot/sim/simulated_robot.hpp"

namespace sc = satyrr::robot::control;
namespace ss = satyrr::robot::sim;
using satyrr::robot::index;
using satyrr::robot::Motor;

namespace {
ss::SimConfig config() { return ss::default_sim_config(sc::RobotModel{}); }
constexpr double kPeriod = 1.0 / 833.0;
}  // namespace

TEST(Plant, when_unactuated_from_forward_lean_expect_falls_forward_and_wheel_rolls_back) {
  ss::SimConfig c = config();
  c.initial_pitch_rad = 0.05;
  ss::SimulatedRobot sim(c);
  for (int i = 0; i < 250; ++i) sim.tick(kPeriod);
  EXPECT_LT(sim.truth().x_m, 0.0) << "the free wheel rolls backward under a falling body";
  for (int i = 0; i < 583; ++i) sim.tick(kPeriod);
  EXPECT_GT(sim.truth().pitch_rad, 0.5) << "an unbalanced WIP falls in the direction it leans";
}

TEST(Plant, when_motors_hold_gravity_torque_expect_legs_stay_at_height) {
  ss::SimConfig c = config();
  c.actuation_delay_s = 0.0;  // the held stance is an unstable equilibrium: no delay
  ss::SimulatedRobot sim(c);
  const sc::RobotModel& m = sim.plant().model();
  const double th1 = sc::hip_angle_for_height_rad(m, m.nominal_height_m);
  const double tau = -m.body_mass_kg * m.gravity_mps2 * m.leg_link_length_m * std::sin(th1);
  for (int i = 0; i < 416; ++i) {
    sim.plant().set_motor_torques({tau, tau, 0.0, 0.0});
    sim.tick(kPeriod);
  }
  EXPECT_NEAR(sim.truth().height_m, m.nominal_height_m, 1e-4)
      << "J_c^T F_g balances the body weight";
  for (int i = 0; i < 416; ++i) {
    sim.plant().set_motor_torques({0.0, 0.0, 0.0, 0.0});
    sim.tick(kPeriod);
  }
  EXPECT_LT(sim.truth().height_m, m.nominal_height_m - 0.05) << "without hip torque the legs fold";
  EXPECT_GT(sim.truth().height_m, 0.0) << "down to the hard stop, not through it";
}

TEST(Plant, actuation_delay_holds_torque_back_and_limits_clamp_it) {
  ss::SimConfig c = config();
  c.actuation_delay_s = 0.002;
  ss::AnalyticPlant plant(c);
  plant.set_motor_torques({0.0, 0.0, 50.0, 0.0});
  plant.advance(1'000'000);
  EXPECT_EQ(plant.joint_states()[index(Motor::kWheelLeft)].torque_nm, 0.0) << "not yet: 2 ms delay";
  plant.advance(1'500'000);
  EXPECT_DOUBLE_EQ(plant.joint_states()[index(Motor::kWheelLeft)].torque_nm, 24.0)
      << "clamped to the 24 N m peak";
  EXPECT_DOUBLE_EQ(plant.peak_requested_torque_nm(), 50.0);
}

TEST(SimDevices, encoder_readings_are_quantised_to_12_bits_on_the_rotor) {
  ss::SimConfig c = config();
  c.initial_pitch_rad = 0.0123;
  ss::SimulatedRobot sim(c);
  sim.motors().enable();
  satyrr::robot::MotorSetReading r;
  sim.motors().cycle({}, sim.now_mono_ns(), r);
  const double step = 2 * M_PI / (4096 * 6.0);
  const double p = r.motors[index(Motor::kWheelLeft)].position_rad;
  EXPECT_NEAR(p / step, std::round(p / step), 1e-6);
  EXPECT_NEAR(p, -0.0123, step / 2 + 1e-12) << "wheel angle relative to the body";
  EXPECT_TRUE(r.motors[0].fresh);
}

TEST(SimDevices, disabled_motors_apply_no_torque_and_report_not_enabled) {
  ss::SimulatedRobot sim(config());
  satyrr::robot::MotorSetReading r;
  satyrr::robot::MotorSetCommand cmd;
  cmd.motors[index(Motor::kWheelLeft)].torque_ff_nm = 5.0;
  EXPECT_EQ(sim.motors().cycle(cmd, 0, r), satyrr::robot::DeviceStatus::kDegraded);
  sim.tick(0.01);
  EXPECT_EQ(sim.plant().joint_states()[index(Motor::kWheelLeft)].torque_nm, 0.0);
  EXPECT_EQ(r.motor_faults[0], satyrr::robot::kMotorFaultNotEnabled);
}

TEST(SimDevices, imu_samples_at_200hz_with_its_own_stamp_and_seeded_noise) {
  ss::SimulatedRobot sim(config(), 5'000'000'000);
  satyrr::robot::ImuSample s;
  std::uint64_t first = 0;
  ASSERT_EQ(sim.imu().poll(sim.now_mono_ns(), s), satyrr::robot::DeviceStatus::kOk);
  first = s.sample_count;
  for (int i = 0; i < 834; ++i) sim.tick(kPeriod);  // just over 1 s
  sim.imu().poll(sim.now_mono_ns(), s);
  EXPECT_EQ(s.sample_count - first, 200u) << "200 Hz";
  EXPECT_EQ((s.sample_stamp_mono_ns - 5'000'000'000) % 5'000'000, 0)
      << "stamped at its 5 ms sample instant";
  EXPECT_LE(sim.now_mono_ns() - s.sample_stamp_mono_ns, 5'000'000)
      << "sample-and-hold age below one IMU period";
  ss::SimulatedRobot again(config(), 5'000'000'000);
  for (int i = 0; i < 834; ++i) again.tick(kPeriod);
  satyrr::robot::ImuSample s2;
  again.imu().poll(again.now_mono_ns(), s2);
  EXPECT_EQ(s.pitch_rad, s2.pitch_rad) << "same seed, same noise";
  EXPECT_NE(s.pitch_rad, sim.truth().pitch_rad) << "noise is applied";
}

TEST(SimConfig, deployed_yaml_sim_section_parses_and_rejects_slow_integration) {
  auto root = satyrr::config::ConfigSection::load_file(SATYRR_ROBOT_MODEL_YAML);
  const sc::RobotModel m = sc::parse_robot_model(root.section("model"));
  const ss::SimConfig c = ss::parse_sim_config(root.section("sim"), m);
  EXPECT_GE(c.integration_rate_hz, 10000.0);
  EXPECT_EQ(c.encoder_counts_per_rev, 4096);
  EXPECT_DOUBLE_EQ(c.imu_rate_hz, 200.0);
  // Below one RK4 step per 833 Hz robot tick (the bound by convergence, tests/experiment).
  auto slow = satyrr::config::ConfigSection::load_string("integration_rate_hz: 500\n", "s.yaml");
  EXPECT_THROW(ss::parse_sim_config(slow, m), satyrr::config::ConfigError);
}

TEST(SimConfig, when_built_in_code_expect_defaults_valid_and_the_plant_refusing_bad_values) {
  const ss::SimConfig d = ss::default_sim_config(sc::RobotModel{});
  EXPECT_NO_THROW(d.validate());
  ss::SimConfig c = d;
  c.integration_rate_hz = 500.0;
  try {
    c.validate();
    FAIL() << "500 Hz integration must be refused";
  } catch (const std::invalid_argument& e) {
    EXPECT_STREQ(e.what(), "sim.integration_rate_hz: must be in [833, 1e+06] (got 500)");
  }
  EXPECT_THROW(ss::AnalyticPlant{c}, std::invalid_argument);
  c = d;
  c.plant.wheel_radius_m = 0.0;
  EXPECT_THROW(ss::SimulatedRobot{c}, std::invalid_argument);
}

namespace {
// Pitch at which the first of the body's contact points (plant.hpp) reaches the ground, from
// the geometry alone: a point (a up, c forward of the axle) touches when
// r + a cos th - c sin th = 0, i.e. th = acos(-r / |p|) - atan2(c, a) (forward, c > 0).
double contact_angle_rad(double r, double a, double c) {
  return std::acos(-r / std::hypot(a, c)) - std::atan2(c, a);
}
double forward_fall_angle_rad(const ss::SimConfig& c, double h, double th1) {
  const double r = c.plant.wheel_radius_m, l = c.plant.leg_link_length_m, d = c.body_half_depth_m;
  return std::min({contact_angle_rad(r, l * std::cos(th1), l * std::sin(th1)),
                   contact_angle_rad(r, h, d),
                   contact_angle_rad(r, h + c.body_top_above_hip_m, d)});
}
double backward_fall_angle_rad(const ss::SimConfig& c, double h) {
  const double r = c.plant.wheel_radius_m, d = c.body_half_depth_m;
  return -std::min(contact_angle_rad(r, h, d), contact_angle_rad(r, h + c.body_top_above_hip_m, d));
}

// Unactuated but for a leg PD holding the nominal height; the fall's end state.
struct Fall {
  double max_abs_pitch_rad = 0.0;
  double final_pitch_rad = 0.0;
  double final_pitch_rate_radps = 0.0;
  ss::PlantState end;
};
Fall fall_from(double pitch_rad, ss::SimulatedRobot& sim) {
  const sc::RobotModel& m = sim.plant().model();
  const double th1_des = sc::hip_angle_for_height_rad(m, m.nominal_height_m);
  ss::PlantState p;
  p.pitch_rad = pitch_rad;
  p.hip_angle_rad = {th1_des, th1_des};
  sim.plant().reset(p);
  Fall f;
  for (int i = 0; i < 4 * 833; ++i) {
    satyrr::robot::MotorSetCommand cmd;
    for (const Motor hip : {Motor::kHipLeft, Motor::kHipRight}) {
      cmd.motors[index(hip)].position_rad = th1_des;
      cmd.motors[index(hip)].kp_nm_per_rad = 200.0;
      cmd.motors[index(hip)].kd_nm_s_per_rad = 2.0;
    }
    sim.plant().set_motor_commands(cmd);
    sim.plant().advance(1'200'000);
    f.max_abs_pitch_rad = std::max(f.max_abs_pitch_rad, std::abs(sim.plant().state().pitch_rad));
  }
  f.end = sim.plant().state();
  f.final_pitch_rad = f.end.pitch_rad;
  f.final_pitch_rate_radps = f.end.pitch_rate_radps;
  return f;
}
}  // namespace

TEST(Plant,
     when_falling_forward_expect_lying_on_the_knees_at_the_geometric_angle_with_impact_speed) {
  const ss::SimConfig c = config();
  ss::SimulatedRobot sim(c);
  const Fall f = fall_from(0.05, sim);
  const double want = forward_fall_angle_rad(c, f.end.height_m, f.end.hip_angle_rad[0]);
  std::printf("forward fall: rests at %.1f deg (geometry %.1f deg), impact %.2f m/s, %d contacts\n",
              f.final_pitch_rad * 180 / M_PI, want * 180 / M_PI,
              sim.plant().peak_impact_speed_mps(), sim.plant().ground_impacts());
  EXPECT_NEAR(f.final_pitch_rad, want, 2.0 * M_PI / 180.0);
  EXPECT_LT(f.max_abs_pitch_rad, want + 5.0 * M_PI / 180.0) << "pitch bounded by the ground";
  EXPECT_LT(std::abs(f.final_pitch_rate_radps), 0.05) << "lying still";
  EXPECT_TRUE(sim.plant().ground_contact());
  EXPECT_GE(sim.plant().ground_impacts(), 1);
  EXPECT_GT(sim.plant().peak_impact_speed_mps(), 1.0) << "a fall from full height hits hard";
  EXPECT_LT(sim.plant().peak_impact_speed_mps(), 5.0);
}

TEST(Plant, when_falling_backward_expect_lying_on_the_torso_at_the_geometric_angle) {
  const ss::SimConfig c = config();
  ss::SimulatedRobot sim(c);
  const Fall f = fall_from(-0.05, sim);
  const double want = backward_fall_angle_rad(c, f.end.height_m);
  std::printf("backward fall: rests at %.1f deg (geometry %.1f deg), impact %.2f m/s\n",
              f.final_pitch_rad * 180 / M_PI, want * 180 / M_PI,
              sim.plant().peak_impact_speed_mps());
  EXPECT_NEAR(f.final_pitch_rad, want, 2.0 * M_PI / 180.0);
  EXPECT_LT(f.max_abs_pitch_rad, -want + 5.0 * M_PI / 180.0);
  EXPECT_GT(sim.plant().peak_impact_speed_mps(), 1.0);
}

TEST(Plant, when_upright_and_balanced_expect_no_ground_contact) {
  ss::SimulatedRobot sim(config());
  sim.tick(kPeriod);
  EXPECT_FALSE(sim.plant().ground_contact());
  EXPECT_EQ(sim.plant().ground_impacts(), 0);
  EXPECT_EQ(sim.plant().peak_impact_speed_mps(), 0.0);
}
