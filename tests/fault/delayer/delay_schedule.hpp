#pragma once
// When the NFQUEUE delayer releases a packet (pure: arrival stamps and a seeded generator in,
// release stamps out; no sockets, no clock).
//
//   release_fifo = max(arrival + delay + U(-jitter, +jitter), previous release_fifo, arrival)
//   reordered packet (probability reorder_percent): release = release_fifo + reorder_extra,
//     and it does not advance the FIFO bound, so the packets after it overtake it.
//   duplicate (probability duplicate_percent): a copy is sent right after the original.
//
// Jitter keeps arrival order (like netem with a rate or a FIFO child qdisc): reordering is a
// separate, explicit fault, so a delay scenario never also reorders.
#include <cstdint>
#include <random>

namespace satyrr::fault {

struct DelayParams {
  double delay_ms = 0.0;
  double jitter_ms = 0.0;          // uniform +-jitter around delay
  double reorder_percent = 0.0;    // share of packets held back
  double reorder_extra_ms = 0.0;   // how much longer a held-back packet waits
  double duplicate_percent = 0.0;  // share of packets sent twice
};

// Throws std::invalid_argument on negative or non-finite values, percentages above 100,
// jitter above delay, or reordering without an extra hold.
void validate(const DelayParams& p);

struct DelayDecision {
  std::int64_t release_ns = 0;
  bool held_back = false;  // chosen for reordering
  bool duplicate = false;
};

class DelaySchedule {
 public:
  DelaySchedule(const DelayParams& params, std::uint64_t seed);
  DelayDecision on_packet(std::int64_t arrival_ns);

 private:
  DelayParams p_;
  std::mt19937_64 rng_;
  std::uniform_real_distribution<double> unit_{0.0, 1.0};
  std::int64_t fifo_bound_ns_ = INT64_MIN;
};

}  // namespace satyrr::fault
