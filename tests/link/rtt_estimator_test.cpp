#include "satyrr/link/rtt_estimator.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <random>

using namespace satyrr::link;

namespace {
constexpr std::int64_t kUs = 1000;
constexpr std::int64_t kMs = 1000 * kUs;

// One exchange: our send at t1 (our clock), forward delay, peer hold, return delay. The peer
// clock reads ours + offset.
EchoStamps exchange(std::int64_t t1, std::int64_t offset, std::int64_t fwd, std::int64_t hold,
                    std::int64_t back) {
  EchoStamps e;
  e.t1_send_realtime_ns = t1;
  e.t2_peer_receive_realtime_ns = t1 + fwd + offset;
  e.t3_peer_send_realtime_ns = e.t2_peer_receive_realtime_ns + hold;
  e.t4_receive_realtime_ns = t1 + fwd + hold + back;
  return e;
}
}  // namespace

TEST(RttEstimator, symmetric_exchange_gives_exact_rtt_and_offset) {
  const RttSample s = rtt_sample_from(
      exchange(1'700'000'000LL * 1000 * kMs, -3 * kMs, 200 * kUs, 900 * kUs, 200 * kUs));
  ASSERT_TRUE(s.valid);
  EXPECT_EQ(s.rtt_ns, 400 * kUs);  // hold time removed
  EXPECT_EQ(s.offset_ns, -3 * kMs);
}

TEST(RttEstimator, inconsistent_stamps_are_rejected) {
  RttEstimator est(2000 * kMs, 8, 16);
  EchoStamps e = exchange(10 * kMs, 0, 100 * kUs, 1 * kMs, 100 * kUs);
  e.t3_peer_send_realtime_ns +=
      5 * kMs;  // peer claims it held the sample longer than the round trip
  EXPECT_FALSE(est.on_echo(e, 1).valid);
  EXPECT_EQ(est.rejected(), 1U);
  EXPECT_FALSE(est.offset().valid);
}

TEST(RttEstimator, min_rtt_filter_recovers_known_offset_under_asymmetric_jitter) {
  const std::int64_t offset = 5 * kMs + 123 * kUs;  // peer clock ahead
  std::mt19937_64 rng(42);
  std::exponential_distribution<double> queue(1.0 / 300.0);  // mean 300 us queueing
  std::uniform_int_distribution<int> coin(0, 3);
  RttEstimator est(2000 * kMs, 8, 64);
  double naive_sum = 0.0;
  const int n = 2000;
  for (int i = 0; i < n; ++i) {
    // Queueing mostly on the forward leg (3 in 4), base delay 100 us each way.
    const auto q = static_cast<std::int64_t>(queue(rng) * static_cast<double>(kUs));
    const bool fwd_queued = coin(rng) != 0;
    const std::int64_t fwd = 100 * kUs + (fwd_queued ? q : 0);
    const std::int64_t back = 100 * kUs + (fwd_queued ? 0 : q);
    const std::int64_t t1 = 1'000 * kMs + i * kMs;
    const RttSample s = est.on_echo(exchange(t1, offset, fwd, 700 * kUs, back), t1);
    naive_sum += static_cast<double>(s.offset_ns);
  }
  ASSERT_TRUE(est.offset().valid);
  // Estimate within 10 us of the truth; the plain mean is biased by ~ +100 us.
  EXPECT_LT(std::abs(est.offset().peer_minus_local_ns - offset), 10 * kUs);
  EXPECT_GT(naive_sum / n - static_cast<double>(offset), 50.0 * kUs);
  EXPECT_EQ(est.accepted(), static_cast<std::uint64_t>(n));
  const LatencySummary rtt = est.rtt().window_summary();
  ASSERT_TRUE(rtt.valid);
  EXPECT_GE(rtt.p50_ms, 0.2);  // base 200 us round trip plus queueing
  EXPECT_LT(rtt.p50_ms, 0.6);
}
