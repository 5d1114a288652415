#include "satyrr/common/latest_slot.hpp"

#include <gtest/gtest.h>

#include <atomic>
#include <functional>
#include <thread>

namespace {
struct Sample {
  std::uint64_t seq;
  double a, b, c;  // all derived from seq: a torn read would break the relation
};
}  // namespace

TEST(LatestSlot, empty_slot_reads_nothing) {
  satyrr::LatestSlot<Sample> slot;
  Sample s{};
  EXPECT_EQ(slot.read(s), 0U);
}

TEST(LatestSlot, reader_never_sees_a_torn_sample_under_concurrent_writes) {
  satyrr::LatestSlot<Sample> slot;
  std::atomic<bool> done{false};
  std::thread writer([&] {
    for (std::uint64_t i = 1; i <= 200000; ++i) {
      const double d = static_cast<double>(i);
      slot.write({i, d, 2 * d, 3 * d});
    }
    done = true;
  });
  std::uint64_t last = 0;
  std::uint64_t reads = 0;
  while (!done || reads == 0) {
    Sample s{};
    const auto n = slot.read(s);
    if (n == 0) continue;
    ++reads;
    ASSERT_EQ(s.a, static_cast<double>(s.seq));
    ASSERT_EQ(s.b, 2 * s.a);
    ASSERT_EQ(s.c, 3 * s.a);
    ASSERT_GE(s.seq, last);
    last = s.seq;
  }
  writer.join();
  Sample s{};
  EXPECT_EQ(slot.read(s), 200000U);
  EXPECT_EQ(s.seq, 200000U);
}

// Deterministic interleavings through the slot's probe: a writer frozen with a copy half
// stored, and a writer that completes a whole write during every copy of a reader.
namespace {
struct ProbeState {
  std::atomic<int> freeze_at{-1};  // copy index at which the writer stops (-1: never)
  std::atomic<int> frozen_at{-1};  // copy index the writer is stopped at
  std::atomic<bool> release{false};
  std::atomic<int> reader_copies{0};
  std::function<void()> on_reader_copied;  // runs on the reader's thread
};
ProbeState g_probe;

struct TestProbe {
  static void writer_mid_copy(int copy) noexcept {
    if (g_probe.freeze_at.load() != copy) return;
    g_probe.frozen_at.store(copy);
    while (!g_probe.release.exchange(false)) std::this_thread::yield();
    g_probe.frozen_at.store(-1);
  }
  static void reader_copied() noexcept {
    g_probe.reader_copies.fetch_add(1);
    if (g_probe.on_reader_copied) g_probe.on_reader_copied();
  }
};

using ProbedSlot = satyrr::LatestSlot<Sample, TestProbe>;

Sample sample(std::uint64_t seq) {
  const double d = static_cast<double>(seq);
  return {seq, d, 2 * d, 3 * d};
}

void wait_frozen_at(int copy) {
  while (g_probe.frozen_at.load() != copy) std::this_thread::yield();
}
}  // namespace

TEST(LatestSlot,
     reader_of_a_writer_frozen_mid_write_gets_the_previous_complete_sample_in_one_copy) {
  ProbedSlot slot;
  slot.write(sample(1));
  g_probe.reader_copies = 0;
  g_probe.freeze_at = 2 % static_cast<int>(ProbedSlot::kCopies);  // write 2's copy
  std::thread writer([&] {
    slot.write(sample(2));
    slot.write(sample(3));
  });

  // Write 2 half stored: the reader takes write 1 at once.
  wait_frozen_at(g_probe.freeze_at);
  Sample s{};
  EXPECT_EQ(slot.read(s), 1U);
  EXPECT_EQ(s.seq, 1U);
  EXPECT_EQ(s.c, 3.0) << "torn sample";
  EXPECT_EQ(g_probe.reader_copies.load(), 1) << "no retry while the writer is frozen";

  // Write 2 complete, write 3 half stored: the reader takes write 2 at once.
  g_probe.freeze_at = 3 % static_cast<int>(ProbedSlot::kCopies);
  g_probe.release = true;
  wait_frozen_at(g_probe.freeze_at);
  EXPECT_EQ(slot.read(s), 2U);
  EXPECT_EQ(s.seq, 2U);
  EXPECT_EQ(s.c, 6.0) << "torn sample";
  EXPECT_EQ(g_probe.reader_copies.load(), 2);

  g_probe.freeze_at = -1;
  g_probe.release = true;
  writer.join();
  EXPECT_EQ(slot.read(s), 3U);
  EXPECT_EQ(slot.write_count(), 3U);
}

TEST(LatestSlot, reader_overtaken_by_fewer_writes_than_copies_keeps_the_sample_it_copied) {
  ProbedSlot slot;
  slot.write(sample(1));
  std::uint64_t next = 2;
  g_probe.reader_copies = 0;
  g_probe.on_reader_copied = [&] {
    for (std::uint64_t i = 1; i < ProbedSlot::kCopies; ++i) slot.write(sample(next++));
  };
  Sample s{};
  EXPECT_EQ(slot.read(s), 1U) << "newest when the read began";
  EXPECT_EQ(s.seq, 1U);
  EXPECT_EQ(s.b, 2.0);
  EXPECT_EQ(g_probe.reader_copies.load(), 1);
  g_probe.on_reader_copied = nullptr;
}

TEST(LatestSlot, reader_overtaken_on_every_copy_reports_no_sample_after_the_bound) {
  ProbedSlot slot;
  slot.write(sample(1));
  std::uint64_t next = 2;
  g_probe.reader_copies = 0;
  // kCopies complete writes during each copy: the one being copied is reused.
  g_probe.on_reader_copied = [&] {
    for (std::uint64_t i = 0; i < ProbedSlot::kCopies; ++i) slot.write(sample(next++));
  };
  Sample s = sample(99);
  EXPECT_EQ(slot.read(s), 0U) << "gives up: no new sample this time";
  EXPECT_EQ(s.seq, 99U) << "out untouched";
  EXPECT_EQ(g_probe.reader_copies.load(), ProbedSlot::kReadAttempts);
  g_probe.on_reader_copied = nullptr;

  // Undisturbed, the next read gets the newest sample and the count of every write.
  const std::uint64_t writes = 1 + ProbedSlot::kReadAttempts * ProbedSlot::kCopies;
  EXPECT_EQ(slot.read(s), writes);
  EXPECT_EQ(s.seq, writes);
  EXPECT_EQ(s.b, 2.0 * static_cast<double>(writes));
}

TEST(LatestSlot, reader_overtaken_once_retries_and_gets_the_newer_sample) {
  ProbedSlot slot;
  slot.write(sample(1));
  std::uint64_t next = 2;
  g_probe.reader_copies = 0;
  g_probe.on_reader_copied = [&] {
    if (g_probe.reader_copies.load() > 1) return;
    for (std::uint64_t i = 0; i < ProbedSlot::kCopies; ++i) slot.write(sample(next++));
  };
  Sample s{};
  const std::uint64_t newest = 1 + ProbedSlot::kCopies;
  EXPECT_EQ(slot.read(s), newest);
  EXPECT_EQ(s.seq, newest);
  EXPECT_EQ(g_probe.reader_copies.load(), 2);
  g_probe.on_reader_copied = nullptr;
}
