#pragma once
// Round trip and clock offset from an echo (NTP, RFC 5905):
//   t1 our send stamp (echoed back), t2 peer receive stamp, t3 peer send stamp,
//   t4 our receive stamp;  t1, t4 on our clock, t2, t3 on the peer's.
//   rtt    = (t4 - t1) - (t3 - t2)            (time on the wire, peer hold time removed)
//   offset = ((t2 - t1) + (t3 - t4)) / 2      (peer clock - our clock, theta)
// The offset of one echo is wrong by half the path asymmetry of that echo; queueing adds to
// one leg only, so the estimate is the offset of the minimum-RTT echo among the last N
// (the least-queued one). An echo with rtt < 0 (stamps inconsistent) is rejected.
// Single-threaded, no allocation after construction.
#include <cstdint>
#include <vector>

#include "satyrr/link/windowed_histogram.hpp"

namespace satyrr::link {

struct EchoStamps {
  std::int64_t t1_send_realtime_ns = 0;          // ours, echoed
  std::int64_t t2_peer_receive_realtime_ns = 0;  // peer clock
  std::int64_t t3_peer_send_realtime_ns = 0;     // peer clock
  std::int64_t t4_receive_realtime_ns = 0;       // ours
};

struct RttSample {
  bool valid = false;
  std::int64_t rtt_ns = 0;
  std::int64_t offset_ns = 0;
};

// Pure: one echo -> rtt and offset (valid = rtt >= 0).
RttSample rtt_sample_from(const EchoStamps& e) noexcept;

// Trivial for LatestSlot: value-initialise it.
struct ClockOffset {
  bool valid;
  std::int64_t peer_minus_local_ns;
  std::int64_t rtt_ns;  // of the echo the estimate came from
};

class RttEstimator {
 public:
  RttEstimator(std::int64_t window_ns, int sub_windows, int offset_filter_samples);

  // Records the rtt (windowed by receive_mono_ns) and refreshes the offset estimate.
  RttSample on_echo(const EchoStamps& e, std::int64_t receive_mono_ns) noexcept;
  ClockOffset offset() const noexcept { return offset_; }
  WindowedHistogram& rtt() noexcept { return rtt_; }
  std::uint64_t accepted() const noexcept { return accepted_; }
  std::uint64_t rejected() const noexcept { return rejected_; }

 private:
  WindowedHistogram rtt_;
  std::vector<RttSample> ring_;
  std::size_t next_ = 0;
  std::size_t filled_ = 0;
  ClockOffset offset_{};
  std::uint64_t accepted_ = 0;
  std::uint64_t rejected_ = 0;
};

}  // namespace satyrr::link
