// One field table, three walks: the YAML reader (file:line: key errors), validate_fields()
// (the same reasons without file and line) and the example writer, on a test struct that
// uses every kind of field.
#include <gtest/gtest.h>

#include <array>
#include <cstdint>
#include <stdexcept>
#include <string>

#include "satyrr/common/config_example.hpp"
#include "satyrr/common/config_fields.hpp"
#include "satyrr/common/config_table_reader.hpp"

namespace walk_test {

using satyrr::Range;
namespace fields = satyrr::fields;

enum class Mode { kSlow, kFast };
inline constexpr fields::Named<Mode> kModeNames[] = {{"slow", Mode::kSlow}, {"fast", Mode::kFast}};

struct Inner {
  double low_m = 1.0;
  double high_m = 2.0;
};

template <class V, fields::Of<Inner> C>
void visit_fields(V& v, C& c) {
  v.number("low_m", c.low_m, Range::positive(), "lower");
  v.number("high_m", c.high_m, Range::positive(), "upper");
}

void check_rules(const Inner& c, const fields::RuleCheck& r) {
  r.require(c.low_m < c.high_m, "high_m", "must exceed low_m");
}

struct Outer {
  double period_s = 0.01;
  std::int32_t count = 3;
  bool on = true;
  std::string file = "state";
  Mode mode = Mode::kFast;
  std::array<double, 2> gains{1.0, 2.0};
  Inner inner;
};

template <class V, fields::Of<Outer> C>
void visit_fields(V& v, C& c) {
  v.reciprocal("rate_hz", "period_s", c.period_s, Range::closed(10.0, 1000.0), "the rate");
  v.integer("count", c.count, 1, 9, "how many");
  v.boolean("on", c.on, "switch");
  v.string("file", c.file, "where",
           {.non_empty_why = "must not be empty", .path_relative_to_file = true});
  v.choice("mode", c.mode, kModeNames, "which");
  v.numbers("gains", c.gains, Range::non_negative(), "two gains");
  v.section("inner", c.inner, "nested");
}

void check_rules(const Outer& c, const fields::RuleCheck& r) {
  r.require(c.inner.high_m < 10.0 * c.gains[1] + 100.0, "inner.high_m", "must stay reachable");
  r.require(c.count != 7, "count", "must not be 7");
}

// A list of exactly two elements, a list of up to three, a required key, and an element rule.
struct Leg {
  double length_m = 1.0;
  double mass_kg = 2.0;
};

template <class V, fields::Of<Leg> C>
void visit_fields(V& v, C& c) {
  v.required("length_m", c.length_m, Range::positive(), "how long");
  v.number("mass_kg", c.mass_kg, Range::positive(), "how heavy");
}

struct Frame {
  std::array<Leg, 2> legs{};
  std::array<double, 2> widths_m{0.1, 0.2};
  int tag_count = 0;
  std::array<Leg, 3> tags{};
};

template <class V, fields::Of<Frame> C>
void visit_fields(V& v, C& c) {
  v.list("legs", 2, {"needs exactly 2 legs", true}, "left, right", [&c](auto& e, std::size_t i) {
    visit_fields(e, c.legs[i]);
    e.number("width_m", c.widths_m[i], Range::positive(), "the leg's width");
  });
  v.list_up_to("tags", c.tag_count, 3, {"at most 3 tags"}, "optional tags",
               [&c](auto& e, std::size_t i) { visit_fields(e, c.tags[i]); });
}

void check_rules(const Frame& c, const fields::RuleCheck& r) {
  r.require(c.legs[1].length_m == c.legs[0].length_m, "legs[1].length_m",
            "must equal legs[0].length_m");
}

}  // namespace walk_test

namespace {

using satyrr::config::ConfigError;
using satyrr::config::ConfigSection;
using walk_test::Outer;

Outer read(const std::string& yaml, const std::string& name = "t.yaml") {
  auto root = ConfigSection::load_string(yaml, name);
  auto s = root.section("outer");
  Outer c;
  satyrr::config::read_table(s, c);
  root.finish();
  return c;
}

std::string read_error(const std::string& yaml) {
  try {
    read(yaml);
  } catch (const ConfigError& e) {
    return e.what();
  }
  return "(no error)";
}

std::string validate_error(const Outer& c) {
  try {
    satyrr::fields::validate_fields(c, satyrr::FieldCheck("outer"));
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "(valid)";
}

TEST(ConfigTableWalk, when_keys_absent_expect_member_defaults_and_when_given_expect_them_used) {
  const Outer d = read("outer: {}\n");
  EXPECT_DOUBLE_EQ(d.period_s, 0.01) << "an absent reciprocal key keeps the member exactly";
  EXPECT_EQ(d.file, "state");
  const Outer c = read(
      "outer:\n  rate_hz: 200\n  count: 5\n  on: false\n  file: /abs\n  mode: slow\n"
      "  gains: [3, 4]\n  inner:\n    low_m: 0.5\n");
  EXPECT_DOUBLE_EQ(c.period_s, 1.0 / 200.0);
  EXPECT_EQ(c.count, 5);
  EXPECT_FALSE(c.on);
  EXPECT_EQ(c.file, "/abs");
  EXPECT_EQ(c.mode, walk_test::Mode::kSlow);
  EXPECT_DOUBLE_EQ(c.gains[1], 4.0);
  EXPECT_DOUBLE_EQ(c.inner.low_m, 0.5);
  EXPECT_DOUBLE_EQ(c.inner.high_m, 2.0);
}

TEST(ConfigTableWalk, when_relative_path_expect_it_taken_relative_to_the_files_folder) {
  EXPECT_EQ(read("outer:\n  file: run/x\n", "/etc/satyrr/t.yaml").file, "/etc/satyrr/run/x");
  EXPECT_EQ(read("outer: {}\n", "/etc/satyrr/t.yaml").file, "/etc/satyrr/state");
}

TEST(ConfigTableWalk, when_a_value_is_bad_expect_reader_and_validate_to_give_the_same_reason) {
  EXPECT_EQ(read_error("outer:\n  rate_hz: 5\n"),
            "t.yaml:2: outer.rate_hz: must be in [10, 1000] (got 5)");
  EXPECT_EQ(read_error("outer:\n  count: 10\n"),
            "t.yaml:2: outer.count: must be in [1, 9] (got 10)");
  EXPECT_EQ(read_error("outer:\n  file: ''\n"), "t.yaml:2: outer.file: must not be empty");
  EXPECT_EQ(read_error("outer:\n  mode: medium\n"),
            "t.yaml:2: outer.mode: must be one of {slow, fast}, got 'medium'");
  EXPECT_EQ(read_error("outer:\n  gains: [1, -1]\n"),
            "t.yaml:2: outer.gains[1]: must be >= 0 (got -1)");
  EXPECT_EQ(read_error("outer:\n  gains: [1]\n"),
            "t.yaml:2: outer.gains: must have 2 elements (got 1)");

  Outer c;
  c.count = 10;
  EXPECT_EQ(validate_error(c), "outer.count: must be in [1, 9] (got 10)");
  c = Outer{};
  c.period_s = 1.0;
  EXPECT_EQ(validate_error(c), "outer.period_s: must be in [0.001, 0.1] (got 1)");
  c = Outer{};
  c.file.clear();
  EXPECT_EQ(validate_error(c), "outer.file: must not be empty");
  c = Outer{};
  c.gains[1] = -1.0;
  EXPECT_EQ(validate_error(c), "outer.gains[1]: must be >= 0 (got -1)");
  EXPECT_EQ(validate_error(Outer{}), "(valid)");
}

TEST(ConfigTableWalk, when_a_rule_fails_expect_its_key_named_at_its_line_in_both_walks) {
  EXPECT_EQ(read_error("outer:\n  inner:\n    low_m: 3\n"),
            "t.yaml:3: outer.inner.high_m: must exceed low_m")
      << "the section's rule, at the section's mapping (high_m is absent)";
  EXPECT_EQ(read_error("outer:\n  inner:\n    low_m: 3\n    high_m: 2.5\n"),
            "t.yaml:4: outer.inner.high_m: must exceed low_m");
  EXPECT_EQ(read_error("outer:\n  inner:\n    low_m: 200\n    high_m: 300\n"),
            "t.yaml:4: outer.inner.high_m: must stay reachable")
      << "an outer rule on a nested key, at the nested key's line";
  EXPECT_EQ(read_error("outer:\n  on: true\n  count: 7\n"), "t.yaml:3: outer.count: must not be 7");
  Outer c;
  c.inner.low_m = 3.0;
  EXPECT_EQ(validate_error(c), "outer.inner.high_m: must exceed low_m");
  c = Outer{};
  c.count = 7;
  EXPECT_EQ(validate_error(c), "outer.count: must not be 7");
}

TEST(ConfigTableWalk, when_unknown_key_expect_error_at_its_line) {
  EXPECT_EQ(read_error("outer:\n  rate_hzz: 5\n"), "t.yaml:2: outer.rate_hzz: unknown key");
  EXPECT_EQ(read_error("outer:\n  inner:\n    lo_m: 1\n"),
            "t.yaml:3: outer.inner.lo_m: unknown key");
}

TEST(ConfigTableWalk, when_example_written_expect_every_key_with_default_range_and_why) {
  const std::string y = satyrr::fields::example_yaml("outer", Outer{}, "the test struct");
  EXPECT_EQ(y,
            "# the test struct\n"
            "outer:\n"
            "  # the rate (must be in [10, 1000])\n"
            "  rate_hz: 100\n"
            "  # how many (an integer in [1, 9])\n"
            "  count: 3\n"
            "  # switch (true or false)\n"
            "  on: true\n"
            "  # where (a path, relative to this file's folder, not empty)\n"
            "  file: 'state'\n"
            "  # which (one of {slow, fast})\n"
            "  mode: fast\n"
            "  # two gains (2 numbers, each must be >= 0)\n"
            "  gains: [1, 2]\n"
            "  # nested\n"
            "  inner:\n"
            "    # lower (must be > 0)\n"
            "    low_m: 1\n"
            "    # upper (must be > 0)\n"
            "    high_m: 2\n");
  EXPECT_EQ(read("outer:\n" + y.substr(y.find("outer:\n") + 7)).count, 3) << "it reads back";
}

using walk_test::Frame;

Frame read_frame(const std::string& yaml) {
  auto root = ConfigSection::load_string(yaml, "f.yaml");
  auto s = root.section("frame");
  Frame c;
  satyrr::config::read_table(s, c);
  root.finish();
  return c;
}

std::string frame_error(const std::string& yaml) {
  try {
    read_frame(yaml);
  } catch (const ConfigError& e) {
    return e.what();
  }
  return "(no error)";
}

std::string frame_validate_error(const Frame& c) {
  try {
    satyrr::fields::validate_fields(c, satyrr::FieldCheck("frame"));
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "(valid)";
}

TEST(ConfigTableWalk, when_lists_read_expect_each_element_through_its_table) {
  const Frame c = read_frame(
      "frame:\n  legs:\n    - {length_m: 3}\n    - {length_m: 3, mass_kg: 4, width_m: 0.5}\n"
      "  tags:\n    - {length_m: 7}\n");
  EXPECT_DOUBLE_EQ(c.legs[1].mass_kg, 4.0);
  EXPECT_DOUBLE_EQ(c.legs[0].mass_kg, 2.0) << "an absent key keeps the element's default";
  EXPECT_DOUBLE_EQ(c.widths_m[1], 0.5);
  EXPECT_DOUBLE_EQ(c.widths_m[0], 0.1);
  EXPECT_EQ(c.tag_count, 1);
  EXPECT_DOUBLE_EQ(c.tags[0].length_m, 7.0);
}

TEST(ConfigTableWalk, when_a_list_is_bad_expect_its_key_or_element_named_at_its_line) {
  EXPECT_EQ(frame_error("frame:\n  legs:\n    - {length_m: 1}\n"),
            "f.yaml:2: frame.legs: needs exactly 2 legs, got 1");
  EXPECT_EQ(frame_error("frame:\n  legs:\n    - {length_m: 1}\n    - {mass_kg: 1}\n"),
            "f.yaml:4: frame.legs[1].length_m: is required");
  EXPECT_EQ(frame_error("frame:\n  legs:\n    - {length_m: 1}\n    - {length_m: 1, foot: 1}\n"),
            "f.yaml:4: frame.legs[1].foot: unknown key");
  EXPECT_EQ(frame_error("frame:\n  legs:\n    - {length_m: 1}\n    -\n      length_m: 2\n"),
            "f.yaml:5: frame.legs[1].length_m: must equal legs[0].length_m")
      << "a rule on an element's key, at the key's line";
  const std::string two_legs = "frame:\n  legs: [{length_m: 1}, {length_m: 1}]\n";
  EXPECT_EQ(frame_error(two_legs + "  tags: [{length_m: 1}, {length_m: 1}, {length_m: 1}, "
                                   "{length_m: 1}]\n"),
            "f.yaml:3: frame.tags: at most 3 tags");
  EXPECT_EQ(frame_error(two_legs + "  tags: [{length_m: -1}]\n"),
            "f.yaml:3: frame.tags[0].length_m: must be > 0 (got -1)");

  Frame c;
  c.legs[1].mass_kg = -1.0;
  EXPECT_EQ(frame_validate_error(c), "frame.legs[1].mass_kg: must be > 0 (got -1)");
  c = Frame{};
  c.widths_m[0] = 0.0;
  EXPECT_EQ(frame_validate_error(c), "frame.legs[0].width_m: must be > 0 (got 0)");
  c = Frame{};
  c.legs[1].length_m = 2.0;
  EXPECT_EQ(frame_validate_error(c), "frame.legs[1].length_m: must equal legs[0].length_m");
  c = Frame{};
  c.tag_count = 4;
  EXPECT_EQ(frame_validate_error(c), "frame.tags: at most 3 tags");
  c.tag_count = 1;
  c.tags[0].length_m = 0.0;
  EXPECT_EQ(frame_validate_error(c), "frame.tags[0].length_m: must be > 0 (got 0)");
  EXPECT_EQ(frame_validate_error(Frame{}), "(valid)");
}

TEST(ConfigTableWalk, when_lists_written_expect_each_element_and_the_example_to_read_back) {
  Frame f;
  f.tag_count = 1;
  const std::string y = satyrr::fields::example_yaml("frame", f, "the frame");
  EXPECT_EQ(y,
            "# the frame\n"
            "frame:\n"
            "  # left, right (needs exactly 2 legs)\n"
            "  legs:\n"
            "    -\n"
            "      # how long (required, must be > 0)\n"
            "      length_m: 1\n"
            "      # how heavy (must be > 0)\n"
            "      mass_kg: 2\n"
            "      # the leg's width (must be > 0)\n"
            "      width_m: 0.1\n"
            "    -\n"
            "      # how long (required, must be > 0)\n"
            "      length_m: 1\n"
            "      # how heavy (must be > 0)\n"
            "      mass_kg: 2\n"
            "      # the leg's width (must be > 0)\n"
            "      width_m: 0.2\n"
            "  # optional tags (at most 3)\n"
            "  tags:\n"
            "    -\n"
            "      # how long (required, must be > 0)\n"
            "      length_m: 1\n"
            "      # how heavy (must be > 0)\n"
            "      mass_kg: 2\n");
  const Frame back = read_frame(y);
  EXPECT_EQ(satyrr::fields::example_yaml("frame", back, "the frame"), y);
  EXPECT_NE(satyrr::fields::example_yaml("frame", Frame{}).find("  tags: []\n"), std::string::npos);
}

}  // namespace
