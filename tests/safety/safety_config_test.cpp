#include <gtest/gtest.h>

#include <fstream>
#include <stdexcept>
#include <string>

#include "satyrr/robot/safety/safety_config_yaml.hpp"
#include "satyrr/robot/safety/safety_supervisor.hpp"

namespace satyrr::robot::safety {
namespace {

using config::ConfigError;
using config::ConfigSection;

SafetyConfig parse(const std::string& yaml) {
  auto root = ConfigSection::load_string(yaml, "robot.yaml");
  auto c = parse_safety_config(root.section("safety"));
  root.finish();
  return c;
}

// The `safety:` section absent from an otherwise valid file.
SafetyConfig defaults() {
  auto root = ConfigSection::load_string("loop:\n  rate_hz: 833\n", "robot.yaml");
  return parse_safety_config(root.section("safety"));
}

TEST(SafetyConfig, when_section_absent_expect_documented_defaults) {
  const SafetyConfig c = defaults();
  EXPECT_DOUBLE_EQ(c.command_stale_s, 0.1);
  EXPECT_DOUBLE_EQ(c.degrade_loss_percent, 20.0);
  EXPECT_DOUBLE_EQ(c.degrade_latency_p99_ms, 40.0);
  EXPECT_DOUBLE_EQ(c.recover_loss_percent, 10.0);
  EXPECT_DOUBLE_EQ(c.recover_latency_p99_ms, 25.0);
  EXPECT_DOUBLE_EQ(c.recover_hold_s, 1.0);
  EXPECT_DOUBLE_EQ(c.safe_stop_decel_mps2, 1.0);
  EXPECT_DOUBLE_EQ(c.degraded_speed_cap_mps, 0.5);
  EXPECT_DOUBLE_EQ(c.imu_stale_s, 0.05);
  EXPECT_DOUBLE_EQ(c.torque_limit_hold_s, 0.5);
  EXPECT_DOUBLE_EQ(c.session_timeout_s, 1.0);
  EXPECT_DOUBLE_EQ(c.arm.max_forward_velocity_mps, 0.05);
  EXPECT_EQ(c.arm.trigger, ArmTrigger::kRisingEdge);
}

TEST(SafetyConfig, when_example_file_parsed_expect_it_matches_defaults) {
  auto root = ConfigSection::load_file(SATYRR_SAFETY_EXAMPLE_YAML);
  const SafetyConfig c = parse_safety_config(root.section("safety"));
  root.finish();
  const SafetyConfig d = defaults();
  EXPECT_DOUBLE_EQ(c.command_stale_s, d.command_stale_s);
  EXPECT_DOUBLE_EQ(c.estop_decel_mps2, d.estop_decel_mps2);
  EXPECT_DOUBLE_EQ(c.command_limits.tilt_accel_radps2, d.command_limits.tilt_accel_radps2);
  EXPECT_DOUBLE_EQ(c.arm.max_tilt_rate_radps, d.arm.max_tilt_rate_radps);
}

TEST(SafetyConfig, when_values_given_expect_them_used) {
  const SafetyConfig c = parse(
      "safety:\n  command_stale_s: 0.2\n  arm:\n    trigger: hold\n    hold_s: 1.5\n"
      "  command_limits:\n    yaw_rate_radps: 3.0\n");
  EXPECT_DOUBLE_EQ(c.command_stale_s, 0.2);
  EXPECT_EQ(c.arm.trigger, ArmTrigger::kHold);
  EXPECT_DOUBLE_EQ(c.arm.hold_s, 1.5);
  EXPECT_DOUBLE_EQ(c.command_limits.yaw_rate_radps, 3.0);
}

TEST(SafetyConfig, when_recover_threshold_not_below_degrade_expect_error_naming_key) {
  try {
    parse("safety:\n  degrade_loss_percent: 20\n  recover_loss_percent: 20\n");
    FAIL() << "expected ConfigError";
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("recover_loss_percent"), std::string::npos) << e.what();
  }
  EXPECT_THROW(parse("safety:\n  recover_latency_p99_ms: 45\n"), ConfigError);
}

TEST(SafetyConfig, when_inconsistent_or_out_of_range_expect_error) {
  EXPECT_THROW(parse("safety:\n  degraded_speed_cap_mps: 2.0\n"), ConfigError);
  EXPECT_THROW(parse("safety:\n  estop_jerk_mps3: 0\n"), ConfigError);
  EXPECT_THROW(parse("safety:\n  session_timeout_s: 0.05\n"), ConfigError);
  EXPECT_THROW(parse("safety:\n  command_stale_s: -1\n"), ConfigError);
  EXPECT_THROW(parse("safety:\n  arm:\n    max_forward_velocity_mps: 1.0\n"), ConfigError);
  EXPECT_THROW(parse("safety:\n  arm:\n    trigger: sometimes\n"), ConfigError);
  EXPECT_THROW(parse("safety:\n  latch_file: ''\n"), ConfigError);
}

// A DEGRADED cap of 0 would mean "stop" to the supervisor and "no cap" to a reference
// generator that reads 0 as unset: refused, a stop is SAFE_STOP's job (SAFETY.md).
TEST(SafetyConfig, when_degraded_speed_cap_is_zero_expect_error_naming_key) {
  try {
    parse("safety:\n  degraded_speed_cap_mps: 0\n");
    FAIL() << "expected ConfigError";
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("degraded_speed_cap_mps"), std::string::npos) << e.what();
  }
  SafetyConfig c;
  c.degraded_speed_cap_mps = 0.0;
  EXPECT_THROW(c.validate(), std::invalid_argument) << "the core refuses it too";
}

// max_speed_mps merged into control.reference.top_speed_mps (one cap per concern).
TEST(SafetyConfig, when_removed_max_speed_key_given_expect_unknown_key_error) {
  EXPECT_THROW(parse("safety:\n  max_speed_mps: 1.4\n"), ConfigError);
}

TEST(SafetyConfig, when_unknown_key_expect_error) {
  EXPECT_THROW(parse("safety:\n  comand_stale_s: 0.1\n"), ConfigError);
  EXPECT_THROW(parse("safety:\n  arm:\n    hold: 1\n"), ConfigError);
}

TEST(SafetyConfig, when_latch_file_relative_expect_resolved_against_config_folder) {
  const std::string path = ::testing::TempDir() + "safety_cfg_test.yaml";
  {
    std::ofstream f(path);
    f << "safety:\n  latch_file: run/estop\n";
  }
  auto root = ConfigSection::load_file(path);
  const SafetyConfig c = parse_safety_config(root.section("safety"));
  EXPECT_EQ(c.latch_file.rfind("run/estop"), c.latch_file.size() - 9);
  EXPECT_NE(c.latch_file, "run/estop");
  const SafetyConfig abs = parse("safety:\n  latch_file: /var/lib/satyrr/estop\n");
  EXPECT_EQ(abs.latch_file, "/var/lib/satyrr/estop");
}

// validate(): configs built in code are refused for the parser's reasons, naming the field.
std::string invalid_argument_of(const SafetyConfig& c) {
  try {
    c.validate();
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "(valid)";
}

TEST(SafetyConfig,
     when_built_in_code_expect_defaults_valid_and_bad_values_named_with_field_and_value) {
  EXPECT_EQ(invalid_argument_of(SafetyConfig{}), "(valid)");
  SafetyConfig c;
  c.arm.hold_s = 0.01;
  EXPECT_EQ(invalid_argument_of(c), "safety.arm.hold_s: must be in [0.05, 10] (got 0.01)");
  c = SafetyConfig{};
  c.recover_loss_percent = 30.0;
  EXPECT_EQ(invalid_argument_of(c),
            "safety.recover_loss_percent: must be below degrade_loss_percent (hysteresis)");
  c = SafetyConfig{};
  c.latch_file.clear();
  EXPECT_EQ(invalid_argument_of(c),
            "safety.latch_file: must not be empty (the e-stop latch must persist)");
}

TEST(SafetyConfig, when_supervisor_given_an_invalid_config_built_in_code_expect_refusal) {
  SafetyConfig c;
  c.session_timeout_s = 0.05;  // not above command_stale_s
  EXPECT_THROW(SafetySupervisor{c}, std::invalid_argument);
}

}  // namespace
}  // namespace satyrr::robot::safety
