#include "satyrr/link/windowed_histogram.hpp"

#include <algorithm>
#include <stdexcept>

namespace satyrr::link {

LatencySummary summarise_ns(const Histogram& h, std::uint64_t min_count) noexcept {
  LatencySummary s{};
  s.count = h.count();
  s.valid = s.count > 0 && s.count >= min_count;
  if (s.count == 0) return s;
  constexpr double kMsPerNs = 1e-6;
  s.p50_ms = static_cast<double>(h.quantile(0.5)) * kMsPerNs;
  s.p99_ms = static_cast<double>(h.quantile(0.99)) * kMsPerNs;
  s.p999_ms = static_cast<double>(h.quantile(0.999)) * kMsPerNs;
  s.max_ms = static_cast<double>(h.max()) * kMsPerNs;
  return s;
}

namespace {
std::int64_t floor_div(std::int64_t a, std::int64_t b) {
  const std::int64_t q = a / b;
  return (a % b != 0 && ((a < 0) != (b < 0))) ? q - 1 : q;
}
}  // namespace

WindowRing::WindowRing(std::int64_t window_ns, int sub_windows)
    : step_ns_(sub_windows > 0 ? window_ns / sub_windows : 0), n_(sub_windows) {
  if (sub_windows < 1 || step_ns_ < 1) throw std::invalid_argument("WindowRing: bad window");
}

int WindowRing::advance(std::int64_t stamp_ns, std::int64_t& first_cleared_epoch) noexcept {
  const std::int64_t e = floor_div(stamp_ns, step_ns_);
  if (!started_) {
    started_ = true;
    current_ = e;
    first_cleared_epoch = e - n_ + 1;
    return static_cast<int>(n_);  // clear everything once
  }
  if (e <= current_) return 0;
  const std::int64_t steps = std::min(e - current_, n_);
  first_cleared_epoch = e - steps + 1;
  current_ = e;
  return static_cast<int>(steps);
}

std::size_t WindowRing::slot_of(std::int64_t epoch) const noexcept {
  const std::int64_t m = epoch % n_;
  return static_cast<std::size_t>(m < 0 ? m + n_ : m);
}

WindowedHistogram::WindowedHistogram(std::int64_t window_ns, int sub_windows)
    : ring_(window_ns, sub_windows),
      subs_(static_cast<std::size_t>(sub_windows)),
      epochs_(static_cast<std::size_t>(sub_windows), 0) {}

void WindowedHistogram::advance(std::int64_t stamp_ns) noexcept {
  std::int64_t first = 0;
  const int n = ring_.advance(stamp_ns, first);
  for (int i = 0; i < n; ++i) {
    const std::size_t k = ring_.slot_of(first + i);
    subs_[k].reset();
    epochs_[k] = first + i;
  }
}

void WindowedHistogram::record(std::int64_t stamp_ns, std::int64_t value) noexcept {
  advance(stamp_ns);
  subs_[ring_.slot_of(ring_.current())].record(value);
  total_.record(value);
}

LatencySummary WindowedHistogram::window_summary(std::uint64_t min_count) noexcept {
  scratch_.reset();
  for (std::size_t k = 0; k < subs_.size(); ++k) {
    if (ring_.in_window(epochs_[k])) scratch_.merge(subs_[k]);
  }
  return summarise_ns(scratch_, min_count);
}

WindowedCounts::WindowedCounts(std::int64_t window_ns, int sub_windows)
    : ring_(window_ns, sub_windows), subs_(static_cast<std::size_t>(sub_windows)) {}

void WindowedCounts::advance(std::int64_t stamp_ns) noexcept {
  std::int64_t first = 0;
  const int n = ring_.advance(stamp_ns, first);
  for (int i = 0; i < n; ++i) {
    Sub& s = subs_[ring_.slot_of(first + i)];
    s = Sub{};
    s.epoch = first + i;
  }
}

void WindowedCounts::add(std::int64_t stamp_ns, int lane, std::int64_t delta) noexcept {
  advance(stamp_ns);
  subs_[ring_.slot_of(ring_.current())].lanes[lane] += delta;
}

std::int64_t WindowedCounts::sum(int lane) const noexcept {
  std::int64_t total = 0;
  for (const Sub& s : subs_) {
    if (ring_.in_window(s.epoch)) total += s.lanes[lane];
  }
  return total;
}

}  // namespace satyrr::link
