// A seeded channel drops, delays (reorders), duplicates and replays a known set of samples;
// the monitor's counts must equal what was injected, across a wrap of the sequence counter.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdint>
#include <random>
#include <unordered_set>
#include <vector>

#include "satyrr/link/stream_monitor.hpp"

using namespace satyrr::link;

namespace {

struct Injected {
  std::vector<std::uint32_t> order;  // arrival order of seqs
  std::uint64_t dropped = 0;
  std::uint64_t duplicates = 0;
  std::uint64_t replayed = 0;
  std::uint64_t late = 0;  // first arrivals overtaken by a higher seq
  std::uint32_t longest_drop_run = 0;
  std::uint64_t unique_delivered = 0;
};

Injected make_channel(std::uint64_t seed, std::uint32_t first, std::uint32_t n,
                      std::uint32_t window) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  std::uniform_int_distribution<int> delay(1, 20);
  struct Ev {
    double key;
    std::uint32_t seq;
    bool replay;
  };
  std::vector<Ev> evs;
  Injected inj;
  std::uint32_t run = 0;
  for (std::uint32_t i = 0; i < n; ++i) {
    const std::uint32_t seq = first + i;  // wraps
    const bool last = i + 1 == n;
    if (!last && i > 0 && u(rng) < 0.05) {
      ++inj.dropped;
      inj.longest_drop_run = std::max(inj.longest_drop_run, ++run);
      continue;
    }
    run = 0;
    const double k = i + (u(rng) < 0.03 && !last ? delay(rng) + 0.5 : 0.0);
    evs.push_back({k, seq, false});
    if (!last && u(rng) < 0.02) {
      ++inj.duplicates;
      evs.push_back({k + delay(rng) + 0.25, seq, false});
    }
    if (i > window + 300 && u(rng) < 0.005) {
      ++inj.replayed;
      evs.push_back({i + 0.1, seq - window - 200 - static_cast<std::uint32_t>(delay(rng)), true});
    }
  }
  std::stable_sort(evs.begin(), evs.end(), [](const Ev& a, const Ev& b) { return a.key < b.key; });
  // Reference for "late": first arrival of a seq after a higher one (serial order from first).
  std::unordered_set<std::uint32_t> seen;
  std::uint32_t max_rel = 0;
  bool any = false;
  for (const Ev& e : evs) {
    inj.order.push_back(e.seq);
    if (e.replay) continue;  // far behind the newest: must be counted as replayed, not late
    const std::uint32_t rel = e.seq - first;
    if (!seen.insert(e.seq).second) continue;
    if (any && rel < max_rel) ++inj.late;
    if (!any || rel > max_rel) max_rel = rel;
    any = true;
  }
  inj.unique_delivered = seen.size();
  return inj;
}

}  // namespace

TEST(RandomisedChannel, counts_equal_the_injected_faults_for_several_seeds) {
  LinkMonitorConfig c;
  c.replay_window = 256;
  c.clocks_synchronised = true;
  const std::uint32_t n = 60000;
  for (std::uint64_t seed : {1ULL, 2ULL, 3ULL, 77ULL, 12345ULL}) {
    const std::uint32_t first = 0xFFFFFFFFU - 30000U;  // crosses the 2^32 wrap half way
    const Injected inj = make_channel(seed, first, n, c.replay_window);
    StreamMonitor m(c);
    std::int64_t t = 0;
    std::uint64_t used = 0;
    for (std::uint32_t seq : inj.order) {
      Arrival a;
      a.session_id = 42;
      a.seq = seq;
      a.receive_mono_ns = (t += 1'000'000);
      if (should_use(m.on_arrival(a))) ++used;
    }
    m.refresh_arrival_summaries();
    const StreamStats s = m.snapshot();
    SCOPED_TRACE("seed " + std::to_string(seed));
    EXPECT_EQ(s.lost, inj.dropped);
    EXPECT_EQ(s.received, inj.unique_delivered);
    EXPECT_EQ(s.received + s.lost, n);
    EXPECT_EQ(s.duplicates, inj.duplicates);
    EXPECT_EQ(s.replayed, inj.replayed);
    EXPECT_EQ(s.reordered, inj.late);
    EXPECT_EQ(used, inj.unique_delivered - inj.late);
    EXPECT_EQ(s.max_loss_run, inj.longest_drop_run);
    EXPECT_GT(inj.late, 100U);  // the channel really did reorder
    EXPECT_NEAR(s.loss_percent_total, 100.0 * static_cast<double>(inj.dropped) / n, 1e-9);
  }
}
