#include "satyrr/common/config_reader.hpp"

#include <gtest/gtest.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <stdexcept>
#include <string>
#include <vector>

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
  EXPECT_NE(std::string(e.what()).find("test.yaml:3: loop.rate_hzz: unknown key"),
            std::string::npos);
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
  auto s = ConfigSection::load_file(
      path, {"loop.rate_hz=500", "devices.inject.silent_after_s=3", "new_list=[1, 2]"});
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
      if (v < 0.0)
        throw std::invalid_argument("thing.v: must be >= 0 (got " + std::to_string(v) + ")");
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
  EXPECT_THROW(satyrr::parse_realtime_config(
                   ConfigSection::load_string("sched_fifo_priority: 150\n", "r.yaml")),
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

// ---- hostile input ---------------------------------------------------------------------

namespace {

std::string temp_path(const std::string& name) { return ::testing::TempDir() + "/" + name; }

void write_text(const std::string& path, const std::string& text) {
  std::FILE* f = std::fopen(path.c_str(), "w");
  ASSERT_NE(f, nullptr) << path;
  std::fwrite(text.data(), 1, text.size(), f);
  std::fclose(f);
}

ConfigError load_error(const std::string& path, const std::vector<std::string>& overrides = {}) {
  try {
    ConfigSection::load_file(path, overrides);
  } catch (const ConfigError& e) {
    return e;
  }
  ADD_FAILURE() << "no ConfigError for " << path;
  return ConfigError("", 0, "", "");
}

bool contains(const ConfigError& e, const std::string& s) {
  return std::string(e.what()).find(s) != std::string::npos;
}

void parse_loop_int(ConfigSection& s) {
  auto loop = s.section("loop");
  loop.integer("cpu", 0, 0, 100);
  loop.finish();
  s.finish();
}

}  // namespace

TEST(ConfigReader, duplicate_key_is_rejected_at_the_second_ones_line) {
  const auto e = error_of("loop:\n  rate_hz: 833\n  status: 1\n  rate_hz: 10\n", parse_loop);
  EXPECT_EQ(e.line(), 4);
  EXPECT_EQ(e.key(), "loop.rate_hz");
  EXPECT_TRUE(contains(e, "test.yaml:4: loop.rate_hz: duplicate key (first given at line 2)"))
      << e.what();
  // At the top level, and inside a list of mappings.
  const auto top = error_of("a: 1\nloop: {rate_hz: 5}\na: 2\n", parse_loop);
  EXPECT_EQ(top.key(), "a");
  EXPECT_EQ(top.line(), 3);
  const auto in_list = error_of("pts:\n  - {t: 1, t: 2}\n", parse_loop);
  EXPECT_EQ(in_list.key(), "pts[0].t");
  // The same key in two different mappings is fine.
  auto ok = ConfigSection::load_string("a: {x: 1}\nb: {x: 2}\n", "t.yaml");
  EXPECT_DOUBLE_EQ(ok.section("b").number("x", 0.0), 2.0);
}

TEST(ConfigReader, duplicate_key_in_a_file_and_in_a_set_override_is_rejected) {
  const std::string path = temp_path("dup.yaml");
  write_text(path, "loop:\n  rate_hz: 833\nloop:\n  rate_hz: 10\n");
  const auto e = load_error(path);
  EXPECT_EQ(e.file(), path);
  EXPECT_EQ(e.line(), 3);
  EXPECT_EQ(e.key(), "loop");
  write_text(path, "loop:\n  rate_hz: 833\n");
  const auto o = load_error(path, {"loop={rate_hz: 1, rate_hz: 2}"});
  EXPECT_EQ(o.key(), "loop.rate_hz");
  EXPECT_TRUE(contains(o, "duplicate key")) << o.what();
}

TEST(ConfigReader, empty_value_is_an_error_not_the_default_but_an_empty_section_is_allowed) {
  for (const char* empty : {"", " ~", " null"}) {
    SCOPED_TRACE(std::string("value '") + empty + "'");
    const auto e = error_of(std::string("loop:\n  rate_hz:") + empty + "\n", parse_loop);
    EXPECT_EQ(e.line(), 2);
    EXPECT_EQ(e.key(), "loop.rate_hz");
    EXPECT_TRUE(contains(e, "test.yaml:2: loop.rate_hz: empty value")) << e.what();
  }
  // Every kind of value.
  auto s = ConfigSection::load_string("i:\nb:\nw:\nc:\nl:\nn:\n", "t.yaml");
  EXPECT_THROW(s.integer("i", 1, 0, 9), ConfigError);
  EXPECT_THROW(s.boolean("b", true), ConfigError);
  EXPECT_THROW(s.string("w", "x"), ConfigError);
  EXPECT_THROW(s.choice("c", "a", {"a", "b"}), ConfigError);
  EXPECT_THROW(s.numbers("l", {1.0}), ConfigError);
  EXPECT_THROW(s.has("n"), ConfigError);
  // A quoted empty string is a value; an empty section means all defaults.
  auto q = ConfigSection::load_string("name: ''\nloop:\n", "t.yaml");
  EXPECT_EQ(q.string("name", "x"), "");
  EXPECT_DOUBLE_EQ(q.section("loop").number("rate_hz", 833.0), 833.0);
  q.finish();
}

TEST(ConfigReader, empty_set_override_is_rejected_naming_it) {
  const std::string path = temp_path("empty_override.yaml");
  write_text(path, "loop:\n  rate_hz: 833\n");
  const auto e = load_error(path, {"loop.rate_hz="});
  EXPECT_EQ(e.file(), "--set loop.rate_hz=");
  EXPECT_EQ(e.key(), "loop.rate_hz");
  EXPECT_TRUE(contains(e, "empty value")) << e.what();
}

TEST(ConfigReader, octal_looking_numbers_are_rejected_saying_why) {
  for (const char* v : {"010", "-010", "+007", "00"}) {
    SCOPED_TRACE(v);
    const auto e = error_of(std::string("loop:\n  cpu: ") + v + "\n", parse_loop_int);
    EXPECT_EQ(e.line(), 2);
    EXPECT_EQ(e.key(), "loop.cpu");
    EXPECT_TRUE(contains(e, "leading zeros are not allowed")) << e.what();
    EXPECT_TRUE(contains(e, "octal")) << e.what();
  }
  EXPECT_TRUE(
      contains(error_of("loop:\n  rate_hz: 0833\n", parse_loop), "leading zeros are not allowed"));
  auto lists = ConfigSection::load_string("a: [1, 010]\nb: [0.5, 012.5]\n", "t.yaml");
  EXPECT_THROW(lists.integers("a", {}, 0, 100), ConfigError);
  EXPECT_THROW(lists.numbers("b", {}), ConfigError);
  // Zero itself, 0.x, hex and ordinary integers are read as before.
  auto s = ConfigSection::load_string("z: 0\nf: 0.25\nh: 0x1F\nd: 10\nn: -0\n", "t.yaml");
  EXPECT_EQ(s.integer("z", 5, 0, 100), 0);
  EXPECT_DOUBLE_EQ(s.number("f", 0.0), 0.25);
  EXPECT_EQ(s.integer("h", 0, 0, 100), 31);
  EXPECT_EQ(s.integer("d", 0, 0, 100), 10);
  EXPECT_EQ(s.integer("n", 5, -1, 100), 0);
}

TEST(ConfigReader, file_over_1_mib_is_rejected_and_one_just_under_is_read) {
  const std::string path = temp_path("big.yaml");
  const std::string head = "a: 1\n#";
  write_text(path,
             head + std::string(satyrr::config::kMaxConfigFileBytes - head.size() - 1, 'x') + "\n");
  EXPECT_EQ(ConfigSection::load_file(path).integer("a", 0, 0, 9), 1) << "exactly 1 MiB is accepted";
  write_text(path,
             head + std::string(satyrr::config::kMaxConfigFileBytes - head.size(), 'x') + "\n");
  const auto e = load_error(path);
  EXPECT_EQ(e.file(), path);
  EXPECT_TRUE(contains(e, "1048577 bytes, over the limit of 1048576 bytes")) << e.what();
  EXPECT_THROW(ConfigSection::load_string(std::string(satyrr::config::kMaxConfigFileBytes + 1, '#'),
                                          "s.yaml"),
               ConfigError);
}

TEST(ConfigReader, non_regular_files_are_refused_before_reading) {
  const auto dev = load_error("/dev/zero");
  EXPECT_TRUE(contains(dev, "/dev/zero: is a character device, not a regular file")) << dev.what();
  const std::string dir = temp_path("a_directory");
  ::mkdir(dir.c_str(), 0755);
  EXPECT_TRUE(contains(load_error(dir), "is a directory, not a regular file"))
      << load_error(dir).what();
  // A FIFO with no writer: opening it for reading would block; it is refused at once.
  const std::string fifo = temp_path("a_fifo");
  ::unlink(fifo.c_str());
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  EXPECT_TRUE(contains(load_error(fifo), "is a FIFO, not a regular file"))
      << load_error(fifo).what();
  ::unlink(fifo.c_str());
}

TEST(ConfigReader, deep_nesting_and_alias_bombs_are_refused) {
  std::string deep = "a: ";
  for (int i = 0; i < 80; ++i) deep += "[";
  for (int i = 0; i < 80; ++i) deep += "]";
  EXPECT_THROW(ConfigSection::load_string(deep + "\n", "t.yaml"), ConfigError);
  // Nine levels of ten aliases each: 10^9 values from a few hundred bytes.
  std::string bomb = "l0: &l0 [x, x, x, x, x, x, x, x, x, x]\n";
  for (int i = 1; i < 9; ++i) {
    const std::string p = "*l" + std::to_string(i - 1);
    bomb += "l" + std::to_string(i) + ": &l" + std::to_string(i) + " [" + p;
    for (int k = 0; k < 9; ++k) bomb += ", " + p;
    bomb += "]\n";
  }
  try {
    ConfigSection::load_string(bomb, "bomb.yaml");
    FAIL() << "an alias bomb must be refused";
  } catch (const ConfigError& e) {
    EXPECT_TRUE(contains(e, "values (aliases?); refused")) << e.what();
  }
}

TEST(ConfigReader, dds_priority_must_be_zero_or_below_the_loop_priority) {
  auto s = ConfigSection::load_string("sched_fifo_priority: 80\ndds_sched_fifo_priority: 70\n",
                                      "r.yaml");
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
                 "realtime.dds_sched_fifo_priority: must be 0 or below sched_fifo_priority (0), so "
                 "a DDS thread "
                 "never preempts the loop (got 1)");
  }
  EXPECT_THROW(satyrr::parse_realtime_config(ConfigSection::load_string(
                   "sched_fifo_priority: 80\ndds_sched_fifo_priority: 80\n", "r.yaml")),
               ConfigError);
}
