#include "satyrr/common/config_reader.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <stdexcept>
#include <string>

#include "satyrr/common/realtime_config_yaml.hpp"

using satyrr::config::ConfigError;
using satyrr::config::ConfigSection;
using satyrr::config::Range;

namespace {

ConfigError error_of(const std::string& yaml, void (*parse)(ConfigSection&)) {
  try {
    auto s = ConfigSection::load_string(yaml, "test.yaml");
    parse(s);
  } catch (const ConfigError& e) {
    return e;
  }
  ADD_FAILURE() << "no ConfigError for:\n" << yaml;
  return ConfigError("", 0, "", "");
}

void parse_loop(ConfigSection& s) {
  auto loop = s.section("loop");
  loop.number("rate_hz", 833.0, Range::positive());
  loop.finish();
  s.finish();
}

}  // namespace

TEST(ConfigReader, reads_values_and_defaults) {
  auto s = ConfigSection::load_string("a: 1.5\nb:\n  c: true\n", "t.yaml");
  EXPECT_DOUBLE_EQ(s.number("a", 0.0), 1.5);
  auto b = s.section("b");
  EXPECT_TRUE(b.boolean("c", false));
  EXPECT_EQ(b.integer("missing", 7, 0, 10), 7);
  b.finish();
  s.finish();
}

TEST(ConfigReader, unknown_nested_key_names_file_line_and_key) {
  const auto e = error_of("loop:\n  rate_hz: 10\n  rate_hzz: 5\n", parse_loop);
  EXPECT_EQ(e.file(), "test.yaml");
  EXPECT_EQ(e.line(), 3);
  EXPECT_EQ(e.key(), "loop.rate_hzz");
  EXPECT_NE(std::string(e.what()).find("test.yaml:3: loop.rate_hzz: unknown key"), std::string::npos);
}

TEST(ConfigReader, out_of_range_value_is_rejected_with_its_line) {
  const auto e = error_of("\nloop:\n  rate_hz: -5\n", parse_loop);
  EXPECT_EQ(e.line(), 3);
  EXPECT_EQ(e.key(), "loop.rate_hz");
  EXPECT_NE(std::string(e.what()).find("must be > 0"), std::string::npos);
}

TEST(ConfigReader, nan_and_inf_and_wrong_type_are_rejected) {
  EXPECT_EQ(error_of("loop:\n  rate_hz: .nan\n", parse_loop).key(), "loop.rate_hz");
  EXPECT_EQ(error_of("loop:\n  rate_hz: .inf\n", parse_loop).key(), "loop.rate_hz");
  EXPECT_EQ(error_of("loop:\n  rate_hz: fast\n", parse_loop).key(), "loop.rate_hz");
  EXPECT_EQ(error_of("loop: 3\n", parse_loop).key(), "loop");
}

TEST(ConfigReader, syntax_error_and_empty_file_and_missing_file) {
  EXPECT_THROW(ConfigSection::load_string("a: [1, 2\n", "x.yaml"), ConfigError);
  EXPECT_THROW(ConfigSection::load_string("", "x.yaml"), ConfigError);
  EXPECT_THROW(ConfigSection::load_string("- 1\n- 2\n", "x.yaml"), ConfigError);
  try {
    ConfigSection::load_file("/nonexistent/robot.yaml");
    FAIL();
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("/nonexistent/robot.yaml"), std::string::npos);
  }
}

TEST(ConfigReader, choice_and_fixed_size_lists) {
  auto s = ConfigSection::load_string("mode: velocity\nk: [1, 2, 3]\n", "t.yaml");
  EXPECT_EQ(s.choice("mode", "stop", {"stop", "velocity"}), "velocity");
  EXPECT_THROW(s.numbers("k", {}, 4), ConfigError);
  auto s2 = ConfigSection::load_string("mode: fly\n", "t.yaml");
  EXPECT_THROW(s2.choice("mode", "stop", {"stop", "velocity"}), ConfigError);
}

TEST(ConfigReader, command_line_overrides_replace_and_create_nested_keys) {
  const std::string path = ::testing::TempDir() + "/override.yaml";
  {
    std::FILE* f = std::fopen(path.c_str(), "w");
    std::fputs("loop:\n  rate_hz: 833\ndevices: {sim_time: lock_step}\n", f);
    std::fclose(f);
  }
  auto s = ConfigSection::load_file(path, {"loop.rate_hz=500", "devices.inject.silent_after_s=3", "new_list=[1, 2]"});
  EXPECT_DOUBLE_EQ(s.section("loop").number("rate_hz", 0.0), 500.0);
  EXPECT_DOUBLE_EQ(s.section("devices").section("inject").number("silent_after_s", 0.0), 3.0);
  EXPECT_EQ(s.numbers("new_list", {}).size(), 2U);
  EXPECT_THROW(ConfigSection::load_file(path, {"no_equals_sign"}), ConfigError);
  EXPECT_THROW(ConfigSection::load_file(path, {"loop.rate_hz.deeper=1"}), ConfigError);
}

TEST(ConfigReader, validated_turns_a_cores_invalid_argument_into_an_error_at_the_section_line) {
  struct Checked {
    double v = 0.0;
    void validate() const {
      if (v < 0.0) throw std::invalid_argument("thing.v: must be >= 0 (got " + std::to_string(v) + ")");
    }
  };
  auto root = ConfigSection::load_string("a: 1\nthing:\n  v: -2\n", "t.yaml");
  auto s = root.section("thing");
  EXPECT_DOUBLE_EQ(satyrr::config::validated(s, Checked{1.0}).v, 1.0);
  try {
    satyrr::config::validated(s, Checked{-2.0});
    FAIL() << "an invalid config must be refused";
  } catch (const ConfigError& e) {
    EXPECT_STREQ(e.what(), "t.yaml:3: thing.v: must be >= 0 (got -2.000000)");
    EXPECT_EQ(e.line(), 3);
  }
}

TEST(ConfigReader, realtime_section_parses_and_a_code_built_config_is_validated) {
  auto s = ConfigSection::load_string("sched_fifo_priority: 80\ncpu_affinity: [1]\n", "r.yaml");
  const satyrr::RealtimeConfig c = satyrr::parse_realtime_config(s);
  EXPECT_EQ(c.sched_fifo_priority, 80);
  ASSERT_EQ(c.cpu_affinity.size(), 1U);
  EXPECT_THROW(satyrr::parse_realtime_config(ConfigSection::load_string("sched_fifo_priority: 150\n", "r.yaml")),
               ConfigError);
  satyrr::RealtimeConfig bad;
  bad.sched_fifo_priority = 150;
  try {
    bad.validate();
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_STREQ(e.what(), "realtime.sched_fifo_priority: must be in [0, 99] (got 150)");
  }
  bad = satyrr::RealtimeConfig{};
  bad.cpu_affinity = {2048};
  EXPECT_THROW(bad.validate(), std::invalid_argument);
}

TEST(ConfigReader, dds_priority_must_be_zero_or_below_the_loop_priority) {
  auto s = ConfigSection::load_string("sched_fifo_priority: 80\ndds_sched_fifo_priority: 70\n", "r.yaml");
  EXPECT_EQ(satyrr::parse_realtime_config(s).dds_sched_fifo_priority, 70);
  satyrr::RealtimeConfig c;
  c.sched_fifo_priority = 80;
  for (int dds : {0, 1, 79}) {
    c.dds_sched_fifo_priority = dds;
    EXPECT_NO_THROW(c.validate()) << dds;
  }
  for (int dds : {80, 81, 100}) {
    c.dds_sched_fifo_priority = dds;
    EXPECT_THROW(c.validate(), std::invalid_argument) << dds;
  }
  // A SCHED_OTHER loop would be preempted by any SCHED_FIFO DDS thread.
  c.sched_fifo_priority = 0;
  c.dds_sched_fifo_priority = 1;
  try {
    c.validate();
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_STREQ(e.what(),
                 "realtime.dds_sched_fifo_priority: must be 0 or below sched_fifo_priority (0), so a DDS thread "
                 "never preempts the loop (got 1)");
  }
  EXPECT_THROW(satyrr::parse_realtime_config(
                   ConfigSection::load_string("sched_fifo_priority: 80\ndds_sched_fifo_priority: 80\n", "r.yaml")),
               ConfigError);
}
