#include "satyrr/common/latest_slot.hpp"

#include <gtest/gtest.h>

#include <atomic>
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
