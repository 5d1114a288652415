#include "satyrr/common/loop_timer.hpp"

#include <gtest/gtest.h>

using satyrr::next_deadline;

TEST(NextDeadline, on_time_step_advances_one_period) {
  const auto a = next_deadline(1000, 1100, 1000);
  EXPECT_EQ(a.next_deadline_ns, 2000);
  EXPECT_EQ(a.skipped_periods, 0);
}

TEST(NextDeadline, step_past_the_next_deadline_skips_and_rephases) {
  const auto a = next_deadline(1000, 3500, 1000);
  EXPECT_EQ(a.next_deadline_ns, 4000);
  EXPECT_EQ(a.skipped_periods, 2);
}

TEST(NextDeadline, finishing_exactly_on_the_next_deadline_counts_one_overrun) {
  const auto a = next_deadline(1000, 2000, 1000);
  EXPECT_EQ(a.next_deadline_ns, 3000);
  EXPECT_EQ(a.skipped_periods, 1);
}

TEST(LoopTimer, runs_periodically_and_counts_cycles) {
  satyrr::LoopTimer t(1'000'000);
  t.start();
  for (int i = 0; i < 20; ++i) {
    t.wait();
    t.finish_step();
  }
  EXPECT_EQ(t.stats().cycles, 20U);
  EXPECT_EQ(t.stats().lateness_ns.count(), 20U);
  EXPECT_GE(t.stats().lateness_ns.min(), 0);
}
