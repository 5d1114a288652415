#include "satyrr/host_check/jitter_stats.hpp"

#include <algorithm>
#include <cmath>

namespace satyrr::host_check {
namespace {
// Nearest-rank percentile of sorted data: the smallest value with at least p of the data at
// or below it.
double percentile_us(const std::vector<std::int64_t>& sorted, double p) {
  const auto n = static_cast<double>(sorted.size());
  auto rank = static_cast<std::size_t>(std::ceil(p * n));
  rank = std::clamp<std::size_t>(rank, 1, sorted.size());
  return static_cast<double>(sorted[rank - 1]) / 1000.0;
}
}  // namespace

JitterStats jitter_stats(std::vector<std::int64_t>& lateness_ns) {
  JitterStats s;
  s.samples = lateness_ns.size();
  if (lateness_ns.empty()) return s;
  std::sort(lateness_ns.begin(), lateness_ns.end());
  s.p50_us = percentile_us(lateness_ns, 0.50);
  s.p99_us = percentile_us(lateness_ns, 0.99);
  s.max_us = static_cast<double>(lateness_ns.back()) / 1000.0;
  return s;
}

}  // namespace satyrr::host_check
