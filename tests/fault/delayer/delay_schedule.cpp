#include "delay_schedule.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace satyrr::fault {

void validate(const DelayParams& p) {
  const double v[] = {p.delay_ms, p.jitter_ms, p.reorder_percent, p.reorder_extra_ms,
                      p.duplicate_percent};
  for (double x : v) {
    if (!std::isfinite(x) || x < 0.0)
      throw std::invalid_argument("delay parameters must be finite and >= 0");
  }
  if (p.reorder_percent > 100.0 || p.duplicate_percent > 100.0) {
    throw std::invalid_argument("percentages must be <= 100");
  }
  if (p.jitter_ms > p.delay_ms) throw std::invalid_argument("jitter must not exceed the delay");
  if (p.reorder_percent > 0.0 && p.reorder_extra_ms <= 0.0) {
    throw std::invalid_argument("reordering needs reorder_extra_ms > 0");
  }
}

DelaySchedule::DelaySchedule(const DelayParams& params, std::uint64_t seed)
    : p_(params), rng_(seed) {
  validate(p_);
}

DelayDecision DelaySchedule::on_packet(std::int64_t arrival_ns) {
  DelayDecision d;
  const double jitter = p_.jitter_ms > 0.0 ? (2.0 * unit_(rng_) - 1.0) * p_.jitter_ms : 0.0;
  const auto hold_ns = static_cast<std::int64_t>(std::llround((p_.delay_ms + jitter) * 1e6));
  const std::int64_t fifo = std::max({arrival_ns + hold_ns, fifo_bound_ns_, arrival_ns});
  d.held_back = p_.reorder_percent > 0.0 && unit_(rng_) * 100.0 < p_.reorder_percent;
  d.duplicate = p_.duplicate_percent > 0.0 && unit_(rng_) * 100.0 < p_.duplicate_percent;
  if (d.held_back) {
    d.release_ns = fifo + static_cast<std::int64_t>(std::llround(p_.reorder_extra_ms * 1e6));
  } else {
    d.release_ns = fifo;
    fifo_bound_ns_ = fifo;
  }
  return d;
}

}  // namespace satyrr::fault
