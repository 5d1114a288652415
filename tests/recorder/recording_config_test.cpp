// The agents' `recording:` section: default off, relative dir resolved against the config's
// folder, refusals naming file, line and key.
#include "satyrr/agent/recording_config.hpp"

#include <gtest/gtest.h>

namespace {

using satyrr::agent::parse_recording_config;
using satyrr::config::ConfigError;
using satyrr::config::ConfigSection;

satyrr::agent::RecordingConfig parse(const std::string& yaml) {
  auto root = ConfigSection::load_string(yaml, "robot.yaml");
  return parse_recording_config(root.section("recording"), "/etc/satyrr");
}

std::string error_of(const std::string& yaml) {
  try {
    parse(yaml);
  } catch (const ConfigError& e) {
    return e.what();
  }
  return "";
}

TEST(RecordingConfig, when_the_section_is_absent_expect_recording_off) {
  const auto c = parse("loop: {}\n");
  EXPECT_FALSE(c.enabled);
}

TEST(RecordingConfig, when_dir_is_relative_expect_it_resolved_against_the_config_folder) {
  const auto c =
      parse("recording:\n  enabled: true\n  dir: bags\n  max_file_mb: 8\n  batch_period_s: 0.05\n");
  EXPECT_TRUE(c.enabled);
  EXPECT_EQ(c.dir, "/etc/satyrr/bags");
  EXPECT_DOUBLE_EQ(c.max_file_mb, 8.0);
  EXPECT_DOUBLE_EQ(c.batch_period_s, 0.05);
}

TEST(RecordingConfig, when_enabled_without_dir_expect_an_error_naming_the_key) {
  EXPECT_NE(error_of("recording:\n  enabled: true\n").find("recording.dir"), std::string::npos);
}

TEST(RecordingConfig, when_a_key_is_unknown_or_out_of_range_expect_file_line_and_key) {
  EXPECT_NE(error_of("recording:\n  enabled: false\n  dirr: x\n")
                .find("robot.yaml:3: recording.dirr: unknown key"),
            std::string::npos)
      << error_of("recording:\n  enabled: false\n  dirr: x\n");
  EXPECT_NE(
      error_of("recording:\n  batch_period_s: 20\n").find("robot.yaml:2: recording.batch_period_s"),
      std::string::npos)
      << error_of("recording:\n  batch_period_s: 20\n");
}

TEST(RecordingConfig, when_built_in_code_with_a_bad_value_expect_validate_to_refuse_it) {
  satyrr::agent::RecordingConfig c;
  c.max_file_mb = 0.0;
  EXPECT_THROW(c.validate(), std::invalid_argument);
}

}  // namespace
