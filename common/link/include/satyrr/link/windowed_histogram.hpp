#pragma once
// Sliding-window histogram: a ring of `sub_windows` satyrr::Histogram sub-windows, each
// covering window_ns / sub_windows of the stamp axis, plus a lifetime total.
// The window holds the current (partial) sub-window and the sub_windows - 1 before it, so it
// spans between window_ns - step and window_ns; the oldest step is dropped as a whole.
// Stamps are monotonic ns of the owning thread; a stamp that goes backwards is recorded into
// the current sub-window. Allocation only in the constructor; single-threaded.
#include <cstdint>
#include <vector>

#include "satyrr/common/histogram.hpp"
#include "satyrr/link/link_snapshot.hpp"

namespace satyrr::link {

// Histogram (ns values) -> summary in ms; valid only with at least min_count (>= 1)
// values (below that the quantiles are still filled in, for display).
LatencySummary summarise_ns(const Histogram& h, std::uint64_t min_count = 1) noexcept;

// Ring bookkeeping shared by the windowed containers: which sub-window a stamp falls into.
class WindowRing {
 public:
  WindowRing(std::int64_t window_ns, int sub_windows);
  // Advances to `stamp_ns`; returns how many slots must be cleared (0..n), starting at the
  // slot after the previous current one. The caller clears them via slot_of(first + i).
  int advance(std::int64_t stamp_ns, std::int64_t& first_cleared_epoch) noexcept;
  std::size_t slot_of(std::int64_t epoch) const noexcept;
  bool in_window(std::int64_t epoch) const noexcept {
    return epoch > current_ - n_ && epoch <= current_;
  }
  std::int64_t current() const noexcept { return current_; }
  int size() const noexcept { return static_cast<int>(n_); }

 private:
  std::int64_t step_ns_;
  std::int64_t n_;
  std::int64_t current_ = 0;
  bool started_ = false;
};

class WindowedHistogram {
 public:
  WindowedHistogram(std::int64_t window_ns, int sub_windows);
  void record(std::int64_t stamp_ns, std::int64_t value) noexcept;
  // Moves the window to `stamp_ns` without recording (drops expired sub-windows).
  void advance(std::int64_t stamp_ns) noexcept;
  // Summary of the window as of the last stamp seen, valid once the window holds at least
  // min_count values. O(sub_windows * Histogram::kBuckets).
  LatencySummary window_summary(std::uint64_t min_count = 1) noexcept;
  LatencySummary total_summary() const noexcept { return summarise_ns(total_); }
  const Histogram& total() const noexcept { return total_; }

 private:
  WindowRing ring_;
  std::vector<Histogram> subs_;
  std::vector<std::int64_t> epochs_;
  Histogram scratch_;
  Histogram total_;
};

// Sliding-window sums of a few signed counters (e.g. received and lost), same ring rules.
class WindowedCounts {
 public:
  static constexpr int kLanes = 2;
  WindowedCounts(std::int64_t window_ns, int sub_windows);
  void add(std::int64_t stamp_ns, int lane, std::int64_t delta) noexcept;
  void advance(std::int64_t stamp_ns) noexcept;
  std::int64_t sum(int lane) const noexcept;

 private:
  struct Sub {
    std::int64_t epoch = 0;
    std::int64_t lanes[kLanes] = {};
  };
  WindowRing ring_;
  std::vector<Sub> subs_;
};

}  // namespace satyrr::link
