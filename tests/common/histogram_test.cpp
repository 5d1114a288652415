#include "satyrr/common/histogram.hpp"

#include <gtest/gtest.h>

using satyrr::Histogram;

TEST(Histogram, quantiles_of_a_uniform_ramp_are_within_bucket_error) {
  Histogram h;
  for (int i = 1; i <= 100000; ++i) h.record(i * 1000);
  EXPECT_EQ(h.count(), 100000U);
  EXPECT_EQ(h.max(), 100000 * 1000);
  EXPECT_EQ(h.min(), 1000);
  EXPECT_NEAR(static_cast<double>(h.quantile(0.5)), 50e6, 50e6 * 0.035);
  EXPECT_NEAR(static_cast<double>(h.quantile(0.99)), 99e6, 99e6 * 0.035);
  EXPECT_EQ(h.quantile(1.0), h.max());
}

TEST(Histogram, small_values_are_exact_and_negative_values_clamp_to_zero) {
  Histogram h;
  h.record(3);
  h.record(-10);
  EXPECT_EQ(h.quantile(0.0), 0);
  EXPECT_EQ(h.quantile(1.0), 3);
}

TEST(Histogram, merge_adds_counts) {
  Histogram a, b;
  a.record(10);
  b.record(1'000'000);
  a.merge(b);
  EXPECT_EQ(a.count(), 2U);
  EXPECT_EQ(a.max(), 1'000'000);
  EXPECT_EQ(a.min(), 10);
}
