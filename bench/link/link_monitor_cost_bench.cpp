// Cost of the link monitor per sample: on_arrival (listener thread) and on_use (loop
// thread), timed one call at a time with CLOCK_MONOTONIC on a synthetic 1 kHz stream with
// 1 % loss, 0.5 % reordering and 0.2 % duplicates. Prints p50/p99/p99.9/max in ns.
//   link_monitor_cost_bench [samples]
#include <algorithm>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <random>
#include <vector>

#include "satyrr/common/clock.hpp"
#include "satyrr/link/link_format.hpp"
#include "satyrr/link/link_monitor.hpp"

namespace {
using namespace satyrr::link;

void print(const char* name, std::vector<std::int64_t>& ns) {
  std::sort(ns.begin(), ns.end());
  auto q = [&](double p) {
    return ns[static_cast<std::size_t>(p * static_cast<double>(ns.size() - 1))];
  };
  std::printf("%-22s n %zu  p50 %lld  p99 %lld  p99.9 %lld  max %lld ns\n", name, ns.size(),
              static_cast<long long>(q(0.5)), static_cast<long long>(q(0.99)),
              static_cast<long long>(q(0.999)), static_cast<long long>(ns.back()));
}
}  // namespace

int main(int argc, char** argv) {
  const std::size_t n =
      argc > 1 ? static_cast<std::size_t>(std::strtoull(argv[1], nullptr, 10)) : 2'000'000;
  LinkMonitorConfig c;  // defaults: 2 s window, 8 sub-windows, publish 0.1 s
  LinkMonitor m(c, LinkSide::kRobot, 0);
  m.adopt_peer_clock_offset(true, 0.05);
  std::mt19937_64 rng(1);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  std::vector<Arrival> arrivals;
  arrivals.reserve(n + n / 100);
  for (std::uint32_t s = 1; arrivals.size() < n; ++s) {
    if (u(rng) < 0.01) continue;
    Arrival a;
    a.session_id = 9;
    a.seq = s;
    a.send_stamp_realtime_ns = 1'700'000'000'000'000'000LL + s * 1'000'000LL;
    a.receive_stamp_realtime_ns =
        a.send_stamp_realtime_ns + 150'000 + static_cast<std::int64_t>(u(rng) * 50'000);
    a.receive_mono_ns = s * 1'000'000LL;
    arrivals.push_back(a);
    if (u(rng) < 0.002) arrivals.push_back(a);
    if (arrivals.size() > 2 && u(rng) < 0.005)
      std::swap(arrivals[arrivals.size() - 1], arrivals[arrivals.size() - 2]);
  }
  std::vector<std::int64_t> arrival_ns(arrivals.size());
  std::vector<std::int64_t> use_ns(arrivals.size());
  std::uint64_t writes = 0;
  std::uint64_t used = 0;
  for (std::size_t i = 0; i < arrivals.size(); ++i) {
    const std::int64_t t0 = satyrr::mono_now_ns();
    const ArrivalVerdict v = m.rx().on_arrival(arrivals[i]);
    const std::int64_t t1 = satyrr::mono_now_ns();
    arrival_ns[i] = t1 - t0;
    if (should_use(v)) ++writes;
    if (i % 6 != 0) {  // the 833 Hz loop sees ~5 of 6
      const std::int64_t t2 = satyrr::mono_now_ns();
      m.rx().on_use(writes, arrivals[i].receive_mono_ns, arrivals[i].receive_mono_ns + 300'000);
      const std::int64_t t3 = satyrr::mono_now_ns();
      use_ns[used++] = t3 - t2;
    }
  }
  use_ns.resize(used);
  std::vector<std::int64_t> clock_ns(200000);
  for (auto& d : clock_ns) {
    const std::int64_t t0 = satyrr::mono_now_ns();
    d = satyrr::mono_now_ns() - t0;
  }
  print("on_arrival", arrival_ns);
  print("on_use", use_ns);
  print("clock read (overhead)", clock_ns);
  m.rx().refresh_arrival_summaries();
  m.rx().refresh_use_summaries();
  std::printf("%s", format_summary(m.report()).c_str());
  return 0;
}
