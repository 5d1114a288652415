#include "satyrr/common/field_check.hpp"

#include <gtest/gtest.h>

#include <functional>
#include <limits>
#include <stdexcept>
#include <string>

namespace {

using satyrr::FieldCheck;
using satyrr::Range;

std::string message_of(const std::function<void()>& f) {
  try {
    f();
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "(no exception)";
}

TEST(Range, describes_itself_as_the_config_reader_does) {
  EXPECT_EQ(Range::positive().describe(), "must be > 0");
  EXPECT_EQ(Range::non_negative().describe(), "must be >= 0");
  EXPECT_EQ(Range::closed(0.05, 10.0).describe(), "must be in [0.05, 10]");
  EXPECT_EQ((Range{0.0, 1.0, true, false}).describe(), "must be in [0, 1)");
  EXPECT_EQ(Range::any().describe(), "must be finite");
  EXPECT_TRUE((Range{0.0, 1.0, true, false}).contains(0.0));
  EXPECT_FALSE((Range{0.0, 1.0, true, false}).contains(1.0));
}

TEST(FieldCheck, a_value_outside_its_range_names_the_field_path_and_the_value) {
  const FieldCheck f("control");
  EXPECT_NO_THROW(f.range("loop_period_s", 0.0012, Range::positive()));
  EXPECT_EQ(message_of([&] { f.at("reference").range("top_speed_mps", -1.0, Range::positive()); }),
            "control.reference.top_speed_mps: must be > 0 (got -1)");
  EXPECT_EQ(
      message_of([&] { f.range("k[2]", std::numeric_limits<double>::quiet_NaN(), Range::any()); }),
      "control.k[2]: must be a finite number (got nan)");
  EXPECT_EQ(
      message_of([&] { f.range("k[0]", std::numeric_limits<double>::infinity(), Range::any()); }),
      "control.k[0]: must be a finite number (got inf)");
}

TEST(FieldCheck, integers_and_rules_fail_with_the_readers_wording) {
  const FieldCheck f("link");
  EXPECT_NO_THROW(f.range("sub_windows", std::int64_t{8}, 1, 64));
  EXPECT_EQ(message_of([&] { f.range("sub_windows", std::int64_t{65}, 1, 64); }),
            "link.sub_windows: must be in [1, 64] (got 65)");
  EXPECT_NO_THROW(f.require(true, "publish_period_s", "must not exceed window_s"));
  EXPECT_EQ(message_of([&] { f.require(false, "publish_period_s", "must not exceed window_s"); }),
            "link.publish_period_s: must not exceed window_s");
  EXPECT_EQ(message_of([&] { FieldCheck("").fail("max_sample_age_s", "must be > 0"); }),
            "max_sample_age_s: must be > 0");
  EXPECT_EQ(message_of([&] { f.fail("", "is inconsistent"); }), "link: is inconsistent");
}

}  // namespace
