#include "satyrr/experiment/transport_model.hpp"

#include <algorithm>
#include <cmath>

#include "satyrr/common/field_check.hpp"

namespace satyrr::experiment {

void TransportParams::validate() const { fields::validate_fields(*this, FieldCheck("transport")); }

TransportModel::TransportModel(const TransportParams& params, std::uint64_t seed)
    : p_(params), rng_(seed) {
  p_.validate();
}

bool TransportModel::send(std::int64_t now_ns, std::span<const std::uint8_t> bytes) noexcept {
  ++sent_;
  std::uniform_real_distribution<double> u(0.0, 1.0);
  const double loss_draw = u(rng_);
  const double jitter = p_.jitter_s * u(rng_);
  if (loss_draw < p_.loss_probability) {
    ++lost_;
    return true;
  }
  if (size_ == kSlots || bytes.size() > kMaxBytes) {
    ++overflow_;
    return false;
  }
  Slot& s = ring_[head_];
  const auto due = now_ns + static_cast<std::int64_t>(std::llround((p_.delay_s + jitter) * 1e9));
  s.due_ns = std::max(due, last_due_ns_);  // in order
  last_due_ns_ = s.due_ns;
  s.size = bytes.size();
  std::memcpy(s.bytes.data(), bytes.data(), bytes.size());
  head_ = (head_ + 1) % kSlots;
  ++size_;
  return true;
}

bool TransportModel::receive(std::int64_t now_ns, std::span<const std::uint8_t>& bytes) noexcept {
  if (size_ == 0) return false;
  const std::size_t tail = (head_ + kSlots - size_) % kSlots;
  const Slot& s = ring_[tail];
  if (s.due_ns > now_ns) return false;
  bytes = std::span<const std::uint8_t>(s.bytes.data(), s.size);
  --size_;
  return true;
}

}  // namespace satyrr::experiment
