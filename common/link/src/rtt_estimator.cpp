#include "satyrr/link/rtt_estimator.hpp"

#include <stdexcept>

namespace satyrr::link {

RttSample rtt_sample_from(const EchoStamps& e) noexcept {
  RttSample s;
  s.rtt_ns = (e.t4_receive_realtime_ns - e.t1_send_realtime_ns) -
             (e.t3_peer_send_realtime_ns - e.t2_peer_receive_realtime_ns);
  // Halve each term before adding so large stamps cannot overflow; keep the remainders.
  const std::int64_t a = e.t2_peer_receive_realtime_ns - e.t1_send_realtime_ns;
  const std::int64_t b = e.t3_peer_send_realtime_ns - e.t4_receive_realtime_ns;
  s.offset_ns = a / 2 + b / 2 + (a % 2 + b % 2) / 2;
  s.valid = s.rtt_ns >= 0;
  return s;
}

RttEstimator::RttEstimator(std::int64_t window_ns, int sub_windows, int offset_filter_samples)
    : rtt_(window_ns, sub_windows) {
  if (offset_filter_samples < 1)
    throw std::invalid_argument("RttEstimator: offset_filter_samples < 1");
  ring_.resize(static_cast<std::size_t>(offset_filter_samples));
}

RttSample RttEstimator::on_echo(const EchoStamps& e, std::int64_t receive_mono_ns) noexcept {
  const RttSample s = rtt_sample_from(e);
  if (!s.valid) {
    ++rejected_;
    return s;
  }
  ++accepted_;
  rtt_.record(receive_mono_ns, s.rtt_ns);
  ring_[next_] = s;
  next_ = (next_ + 1) % ring_.size();
  if (filled_ < ring_.size()) ++filled_;
  const RttSample* best = &ring_[0];
  for (std::size_t i = 1; i < filled_; ++i) {
    if (ring_[i].rtt_ns < best->rtt_ns) best = &ring_[i];
  }
  offset_ = ClockOffset{true, best->offset_ns, best->rtt_ns};
  return s;
}

}  // namespace satyrr::link
