#include <gtest/gtest.h>

#include <stdexcept>
#include <string>

#include "satyrr/robot/control/balance_controller.hpp"
#include "satyrr/robot/control/control_config_yaml.hpp"
#include "satyrr/robot/control/robot_model_yaml.hpp"

namespace sc = satyrr::robot::control;
using satyrr::config::ConfigError;
using satyrr::config::ConfigSection;

TEST(ControlConfig, deployed_robot_model_yaml_parses_with_paper_values) {
  auto root = ConfigSection::load_file(SATYRR_ROBOT_MODEL_YAML);
  const sc::RobotModel m = sc::parse_robot_model(root.section("model"));
  const sc::ControlConfig c = sc::parse_control_config(root.section("control"), m);
  EXPECT_NEAR(m.body_mass_kg + 2 * m.wheel_mass_kg, 6.8, 1e-9) << "paper: robot weighs 6.8 kg";
  EXPECT_NEAR(m.nominal_height_m + m.wheel_radius_m, 0.28, 1e-9)
      << "paper: hip 0.28 m above ground";
  EXPECT_NEAR(c.loop_period_s, 1.0 / 833.0, 1e-12);
  EXPECT_DOUBLE_EQ(c.height.kp_nm_per_rad, 100.0);
  EXPECT_DOUBLE_EQ(c.yaw.kd_nm_s_per_rad, 0.1);
  EXPECT_DOUBLE_EQ(c.reference.top_speed_mps, 1.4);
}

TEST(ControlConfig, paper_k_is_accepted_as_fixed_gain) {
  auto s = ConfigSection::load_string("lqr:\n  gain_source: fixed\n  k: [-180, -640, -120, -70]\n",
                                      "t.yaml");
  const sc::ControlConfig c = sc::parse_control_config(s, sc::RobotModel{});
  EXPECT_EQ(c.lqr.source, sc::GainSource::kFixed);
  EXPECT_DOUBLE_EQ(c.lqr.k[1], -640.0);
}

TEST(ControlConfig, top_speed_without_margin_below_wheel_speed_is_rejected) {
  auto s = ConfigSection::load_string("reference:\n  top_speed_mps: 1.75\n", "t.yaml");
  try {
    sc::parse_control_config(s, sc::RobotModel{});
    FAIL() << "1.75 m/s > 0.9 * 30 rad/s * 0.06 m must be rejected";
  } catch (const ConfigError& e) {
    EXPECT_EQ(e.key(), "reference.top_speed_mps");
    EXPECT_EQ(e.line(), 2);
  }
}

TEST(ControlConfig, unknown_key_and_bad_height_are_rejected) {
  auto s = ConfigSection::load_string("height:\n  kp: 100\n", "t.yaml");
  EXPECT_THROW(sc::parse_control_config(s, sc::RobotModel{}), ConfigError);
  auto m = ConfigSection::load_string("leg_link_length_m: 0.1\nnominal_height_m: 0.25\n", "m.yaml");
  EXPECT_THROW(sc::parse_robot_model(m), ConfigError);
}

// validate(): configs built in code are refused for the parser's reasons, naming the field.
namespace {
std::string invalid_argument_of(const sc::ControlConfig& c) {
  try {
    c.validate();
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "(valid)";
}
}  // namespace

TEST(ControlConfig, default_config_validates_and_a_code_built_bad_one_names_field_and_value) {
  const sc::ControlConfig d = sc::default_control_config(sc::RobotModel{});
  EXPECT_EQ(invalid_argument_of(d), "(valid)");
  sc::ControlConfig c = d;
  c.reference.top_speed_mps = -1.0;
  EXPECT_EQ(invalid_argument_of(c), "control.reference.top_speed_mps: must be > 0 (got -1)");
  c = d;
  c.reference.top_speed_mps = 1.75;
  EXPECT_NE(invalid_argument_of(c).find("control.reference.top_speed_mps: must keep a 10 % margin"),
            std::string::npos);
  c = d;
  c.lqr.q_diag[1] = 0.0;
  EXPECT_EQ(invalid_argument_of(c),
            "control.lqr.q_diag: the pitch weight (second entry) must be > 0");
  c = d;
  c.model.gear_ratio = 0.5;
  EXPECT_EQ(invalid_argument_of(c), "model.gear_ratio: must be in [1, 100] (got 0.5)");
  c = d;
  c.limits.hip_torque_nm = 30.0;
  EXPECT_EQ(invalid_argument_of(c),
            "control.limits.hip_torque_nm: exceeds model.motor_peak_torque_nm");
}

TEST(ControlConfig, balance_controller_refuses_an_invalid_config_built_in_code) {
  sc::ControlConfig c = sc::default_control_config(sc::RobotModel{});
  c.lqr.r = 0.0;
  EXPECT_THROW(sc::BalanceController{c}, std::invalid_argument);
}
