#pragma once
// Publishes a stream at a configured rate from a faster loop: due() is true on the first
// call and then once per period (on average: a 250 Hz stream from an 833 Hz loop goes out
// every 3rd or 4th step). Pure, the time given by the caller; no allocation.
#include <cstdint>

namespace satyrr {

class PublishPacer {
 public:
  explicit PublishPacer(double rate_hz) noexcept
      : period_ns_(rate_hz > 0.0 ? static_cast<std::int64_t>(1e9 / rate_hz) : 0) {}
  bool due(std::int64_t now_ns) noexcept {
    if (period_ns_ <= 0) return false;
    if (started_ && now_ns < next_ns_) return false;
    next_ns_ = started_ ? next_ns_ + period_ns_ : now_ns + period_ns_;
    if (next_ns_ <= now_ns) next_ns_ = now_ns + period_ns_;  // after a stall: no burst
    started_ = true;
    return true;
  }
  std::int64_t period_ns() const noexcept { return period_ns_; }

 private:
  std::int64_t period_ns_;
  std::int64_t next_ns_ = 0;
  bool started_ = false;
};

}  // namespace satyrr
