#pragma once
// The link between the HMI and the robot in the lock-step harness (pure, seeded, no clock):
// each message is delivered delay_s (+ a uniform jitter in [0, jitter_s]) after it was sent,
// or lost with probability loss_probability; deliveries keep the send order (DDS best effort
// over one link does not reorder). Messages are bytes (the CDR a DataWriter would send),
// copied into a fixed ring: no allocation after construction.
#include <array>
#include <cstdint>
#include <cstring>
#include <random>
#include <span>

#include "satyrr/common/config_fields.hpp"
#include "satyrr/common/range.hpp"

namespace satyrr::experiment {

struct TransportParams {
  double delay_s = 0.002;  // one way; assumed: a WiFi hop in the lab (loopback: ~0.1 ms)
  double jitter_s = 0.001;
  double loss_probability = 0.0;
  void validate() const;  // throws std::invalid_argument naming the field
};

// The field table of harness.yaml's `transport:` section.
template <class V, fields::Of<TransportParams> C>
void visit_fields(V& v, C& c) {
  v.number("delay_s", c.delay_s, Range::closed(0.0, 0.2), "one way");
  v.number("jitter_s", c.jitter_s, Range::closed(0.0, 0.1),
           "a uniform extra delay in [0, jitter_s]");
  v.number("loss_probability", c.loss_probability, Range::closed(0.0, 0.9),
           "each message is lost with this probability");
}

class TransportModel {
 public:
  static constexpr std::size_t kMaxBytes = 512;
  static constexpr std::size_t kSlots = 512;  // > (delay + jitter) x the fastest stream's rate

  TransportModel(const TransportParams& params, std::uint64_t seed);
  // Returns false when the ring is full or the message is too large (counted as overflow).
  bool send(std::int64_t now_ns, std::span<const std::uint8_t> bytes) noexcept;
  // The oldest message due by now_ns (its bytes stay valid until the next send/receive).
  bool receive(std::int64_t now_ns, std::span<const std::uint8_t>& bytes) noexcept;
  std::uint64_t sent() const noexcept { return sent_; }
  std::uint64_t lost() const noexcept { return lost_; }
  std::uint64_t overflows() const noexcept { return overflow_; }

 private:
  struct Slot {
    std::int64_t due_ns = 0;
    std::size_t size = 0;
    std::array<std::uint8_t, kMaxBytes> bytes{};
  };
  TransportParams p_;
  std::mt19937_64 rng_;
  std::array<Slot, kSlots> ring_{};
  std::size_t head_ = 0, size_ = 0;
  std::int64_t last_due_ns_ = 0;
  std::uint64_t sent_ = 0, lost_ = 0, overflow_ = 0;
};

}  // namespace satyrr::experiment
