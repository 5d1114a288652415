#include "satyrr/link/sequence_tracker.hpp"

#include <gtest/gtest.h>

#include <cstdint>
#include <initializer_list>

using satyrr::link::SeqEvent;
using satyrr::link::SequenceTracker;

namespace {
void feed(SequenceTracker& t, std::initializer_list<std::uint32_t> seqs) {
  for (std::uint32_t s : seqs) t.on_seq(s);
}
}  // namespace

TEST(SequenceTracker, when_in_order_expect_no_loss) {
  SequenceTracker t(64);
  for (std::uint32_t s = 1; s <= 500; ++s) EXPECT_EQ(t.on_seq(s), SeqEvent::kNew);
  EXPECT_EQ(t.received(), 500U);
  EXPECT_EQ(t.lost(), 0U);
  EXPECT_EQ(t.max_loss_run(), 0U);
}

TEST(SequenceTracker, when_gaps_expect_lost_and_longest_run_counted) {
  SequenceTracker t(64);
  feed(t, {1, 2, 5, 6, 10, 11, 12});  // missing 3,4 and 7,8,9
  EXPECT_EQ(t.received(), 7U);
  EXPECT_EQ(t.lost(), 5U);
  EXPECT_EQ(t.max_loss_run(), 3U);
  for (std::uint32_t s = 13; s < 300; ++s) t.on_seq(s);  // gaps leave the window: final
  EXPECT_EQ(t.lost(), 5U);
  EXPECT_EQ(t.max_loss_run(), 3U);
}

TEST(SequenceTracker, when_late_sample_fills_gap_expect_reordered_and_loss_corrected) {
  SequenceTracker t(64);
  feed(t, {1, 2, 4, 5});
  EXPECT_EQ(t.lost(), 1U);
  EXPECT_EQ(t.on_seq(3), SeqEvent::kLate);
  EXPECT_EQ(t.lost(), 0U);
  EXPECT_EQ(t.reordered(), 1U);
  EXPECT_EQ(t.received(), 5U);
  EXPECT_EQ(t.max_loss_run(), 0U);
  // A run of 4 where the middle arrives late: remaining runs are 1 and 2.
  feed(t, {10, 7});
  EXPECT_EQ(t.lost(), 3U);
  EXPECT_EQ(t.max_loss_run(), 2U);
}

TEST(SequenceTracker, when_duplicates_expect_counted_once) {
  SequenceTracker t(64);
  feed(t, {1, 2, 2, 3, 1, 3, 3});
  EXPECT_EQ(t.received(), 3U);
  EXPECT_EQ(t.duplicates(), 4U);
  EXPECT_EQ(t.lost(), 0U);
  // Duplicate of a late sample.
  feed(t, {5, 4, 4});
  EXPECT_EQ(t.reordered(), 1U);
  EXPECT_EQ(t.duplicates(), 5U);
}

TEST(SequenceTracker, when_seq_older_than_replay_window_expect_replayed) {
  SequenceTracker t(64);
  for (std::uint32_t s = 1; s <= 200; ++s) t.on_seq(s);
  EXPECT_EQ(t.on_seq(137), SeqEvent::kDuplicate);  // 63 behind: still in the window
  EXPECT_EQ(t.on_seq(136), SeqEvent::kReplayed);   // 64 behind: outside
  EXPECT_EQ(t.on_seq(1), SeqEvent::kReplayed);
  EXPECT_EQ(t.replayed(), 2U);
  EXPECT_EQ(t.duplicates(), 1U);
  EXPECT_EQ(t.received(), 200U);
  EXPECT_EQ(t.lost(), 0U);
}

TEST(SequenceTracker, when_seq_wraps_at_2_pow_32_expect_no_spurious_loss) {
  SequenceTracker t(64);
  const std::uint32_t start = 0xFFFFFFF0U;
  std::uint32_t s = start;
  for (int i = 0; i < 40; ++i, ++s) {
    if (s == 0xFFFFFFFEU || s == 2U) continue;  // one lost on each side of the wrap
    EXPECT_EQ(t.on_seq(s), SeqEvent::kNew) << s;
  }
  EXPECT_EQ(t.lost(), 2U);
  EXPECT_EQ(t.received(), 38U);
  EXPECT_EQ(t.on_seq(0xFFFFFFFEU), SeqEvent::kLate);  // late across the wrap
  EXPECT_EQ(t.on_seq(0xFFFFFFFFU), SeqEvent::kDuplicate);
  EXPECT_EQ(t.lost(), 1U);
  EXPECT_EQ(t.reordered(), 1U);
  EXPECT_EQ(t.max_loss_run(), 1U);
}

TEST(SequenceTracker, when_jump_longer_than_window_expect_whole_run_counted) {
  SequenceTracker t(64);
  feed(t, {1, 1002});
  EXPECT_EQ(t.lost(), 1000U);
  EXPECT_EQ(t.max_loss_run(), 1000U);
  for (std::uint32_t s = 1003; s < 1200; ++s) t.on_seq(s);
  EXPECT_EQ(t.max_loss_run(), 1000U);
  EXPECT_EQ(t.lost(), 1000U);
}

TEST(SequenceTracker, when_joining_late_expect_earlier_seqs_not_lost) {
  SequenceTracker t(64);
  feed(t, {100, 101});
  EXPECT_EQ(t.lost(), 0U);
  EXPECT_EQ(t.on_seq(99), SeqEvent::kLate);  // from before our first sample
  EXPECT_EQ(t.on_seq(99), SeqEvent::kDuplicate);
  EXPECT_EQ(t.lost(), 0U);
  EXPECT_EQ(t.received(), 3U);
  for (std::uint32_t s = 102; s < 400; ++s) t.on_seq(s);
  EXPECT_EQ(t.lost(), 0U);
  EXPECT_EQ(t.max_loss_run(), 0U);
}

TEST(SequenceTracker, when_restarted_expect_counters_kept_and_new_space) {
  SequenceTracker t(64);
  feed(t, {1, 2, 6});  // 3 lost, run 3
  t.restart();
  feed(t, {1, 2, 3});  // new session starting again at 1: no duplicates
  EXPECT_EQ(t.duplicates(), 0U);
  EXPECT_EQ(t.received(), 6U);
  EXPECT_EQ(t.lost(), 3U);
  EXPECT_EQ(t.max_loss_run(), 3U);
}

TEST(SequenceTracker, when_window_not_power_of_two_expect_rejected) {
  EXPECT_THROW(SequenceTracker(100), std::invalid_argument);
  EXPECT_THROW(SequenceTracker(32), std::invalid_argument);
}
