#include "satyrr/hmi/pilot_profile.hpp"

#include <gtest/gtest.h>

#include <stdexcept>
#include <string>

#include "satyrr/hmi/hmi_config_yaml.hpp"

using satyrr::config::ConfigError;
using satyrr::config::ConfigSection;
using satyrr::hmi::MappingMode;
using satyrr::hmi::parse_pilot_profile;

namespace {

const std::string kGood = R"(pilot: T
mapping: velocity
calibration:
  theta_h_max_rad: 0.14
velocity_mapping:
  p_db_m: 0.01
  alpha_1: 4.0
  p_swp_m: 0.06
  alpha_2: 10.0
  xdot_max_mps: 1.0
yaw_mapping:
  gamma_db_rad: 0.03
  alpha_1: 1.5
  gamma_swp_rad: 0.15
  gamma_max_rad: 0.40
  yaw_rate_max_radps: 1.5
acceleration_mapping:
  theta_db_rad: 0.02
  alpha: 0.2
)";

ConfigError refusal(const std::string& yaml) {
  try {
    parse_pilot_profile(ConfigSection::load_string(yaml, "pilot.yaml"));
  } catch (const ConfigError& e) {
    return e;
  }
  ADD_FAILURE() << "profile accepted:\n" << yaml;
  return ConfigError("", 0, "", "");
}

std::string replace(std::string s, const std::string& from, const std::string& to) {
  const auto at = s.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  return s.replace(at, from.size(), to);
}

}  // namespace

TEST(PilotProfile, shipped_profiles_of_pilots_a_and_b_load) {
  const auto a =
      satyrr::hmi::load_pilot_profile(SATYRR_SOURCE_DIR "/deploy/config/pilots/pilot_a.yaml");
  const auto b =
      satyrr::hmi::load_pilot_profile(SATYRR_SOURCE_DIR "/deploy/config/pilots/pilot_b.yaml");
  EXPECT_EQ(a.mapping, MappingMode::kAcceleration);
  EXPECT_NEAR(a.tilt.output_max, 1.5 * 3.14159265358979 / 180.0, 1e-5);
  EXPECT_EQ(b.mapping, MappingMode::kVelocity);
  EXPECT_DOUBLE_EQ(b.velocity.output_max, 1.0);
  EXPECT_NEAR(b.velocity.input_max, 0.14, 1e-12);
  EXPECT_NEAR(b.sensitivity_mps_per_rad(), 1.0 / 0.14, 1e-9);
}

TEST(PilotProfile, when_p_max_contradicts_alpha_2_expect_refusal_naming_file_line_key) {
  const auto e = refusal(replace(kGood, "  alpha_2: 10.0\n", "  alpha_2: 10.0\n  p_max_m: 0.15\n"));
  EXPECT_EQ(e.file(), "pilot.yaml");
  EXPECT_EQ(e.key(), "velocity_mapping.p_max_m");
  EXPECT_EQ(e.line(), 10);
  EXPECT_NE(std::string(e.what()).find("0.14"), std::string::npos) << e.what();
}

TEST(PilotProfile, when_first_section_already_reaches_top_speed_expect_refusal) {
  const auto e = refusal(replace(kGood, "alpha_1: 4.0", "alpha_1: 40.0"));
  EXPECT_EQ(e.key(), "velocity_mapping.xdot_max_mps");
}

TEST(PilotProfile, when_switch_point_inside_dead_band_expect_refusal) {
  EXPECT_EQ(refusal(replace(kGood, "gamma_swp_rad: 0.15", "gamma_swp_rad: 0.02")).key(),
            "yaw_mapping.gamma_swp_rad");
}

TEST(PilotProfile, when_tilt_max_contradicts_alpha_expect_refusal) {
  const auto e =
      refusal(replace(kGood, "  alpha: 0.2\n", "  alpha: 0.2\n  theta_r_max_rad: 0.05\n"));
  EXPECT_EQ(e.key(), "acceleration_mapping.theta_r_max_rad");
  EXPECT_EQ(e.line(), 20);
}

TEST(PilotProfile, when_neither_alpha_2_nor_p_max_expect_refusal) {
  EXPECT_EQ(refusal(replace(kGood, "  alpha_2: 10.0\n", "")).key(), "velocity_mapping.alpha_2");
}

TEST(PilotProfile, top_speed_above_the_robots_is_refused_and_unknown_keys_too) {
  EXPECT_EQ(refusal(replace(kGood, "xdot_max_mps: 1.0", "xdot_max_mps: 2.0")).key(),
            "velocity_mapping.xdot_max_mps");
  EXPECT_EQ(refusal(kGood + "spring:\n  stifness_px_npm: 3\n").key(), "spring.stifness_px_npm");
}

// validate(): profiles built in code are refused for the parser's reasons, naming the field.
TEST(PilotProfile,
     when_built_in_code_expect_shipped_profile_valid_and_bad_maps_named_with_field_and_value) {
  const auto b =
      satyrr::hmi::load_pilot_profile(SATYRR_SOURCE_DIR "/deploy/config/pilots/pilot_b.yaml");
  EXPECT_NO_THROW(b.validate());
  const auto message = [](const satyrr::hmi::PilotProfile& p) -> std::string {
    try {
      p.validate();
    } catch (const std::invalid_argument& e) {
      return e.what();
    }
    return "(valid)";
  };
  auto p = b;
  p.velocity.slope_1 = -1.0;
  EXPECT_EQ(message(p), "pilot.velocity.slope_1: must be > 0 (got -1)");
  p = b;
  p.velocity.input_max += 0.05;  // no longer continuous at the saturation point
  EXPECT_NE(message(p).find("pilot.velocity.input_max: contradicts slope_2"), std::string::npos)
      << message(p);
  p = b;
  p.tilt.output_max = 0.6;
  EXPECT_EQ(message(p), "pilot.tilt.output_max: must be in (0, 0.5] (got 0.6)");
  p = b;
  p.spring.rest_px_m = 0.3;
  EXPECT_EQ(message(p), "pilot.spring.rest_px_m: must be in [-0.2, 0.2] (got 0.3)");
}
