#pragma once
// One agent's link monitor: the stream it receives (StreamMonitor), the round trip and clock
// offset from the echo, and Fast DDS's own signals; produces the LinkStats snapshot.
//
// HMI: rx = RobotState. Its listener calls rx().on_arrival() and then on_echo() with the
//      state's CommandEcho (t1, t2) and header/reception stamps (t3, t4); the offset estimate
//      feeds the one-way latency of RobotState.
// Robot: rx = TeleopCommand. No echo arrives; the LinkStats listener calls
//      adopt_peer_clock_offset() with the HMI's reported offset (robot - hmi), which becomes
//      our hmi - robot. RTT stays invalid (the HMI publishes it).
// Threading: as StreamMonitor; on_echo() and adopt_peer_clock_offset() are the single writer
// of the offset, so call only one of them per agent, always from the same thread.
// note_deadline_missed/note_liveliness_lost: any thread (DDS status listeners), relaxed atomics.
// snapshot()/report(): any thread. Construct at setup (allocates ~0.2 MB of histograms).
#include <atomic>
#include <cstdint>

#include "satyrr/common/latest_slot.hpp"
#include "satyrr/link/link_monitor_config.hpp"
#include "satyrr/link/link_snapshot.hpp"
#include "satyrr/link/rtt_estimator.hpp"
#include "satyrr/link/stream_monitor.hpp"

namespace satyrr::link {

// Trivial for LatestSlot: value-initialise it.
struct EchoStats {
  LatencySummary rtt;
  LatencySummary rtt_total;
  std::uint64_t accepted;
  std::uint64_t rejected;
};

class LinkMonitor {
 public:
  // own_session_id: the session of the stream we send (echoes of other sessions are ignored;
  // 0 accepts any). Throws std::invalid_argument when config.validate() does.
  LinkMonitor(const LinkMonitorConfig& config, LinkSide side, std::uint64_t own_session_id);
  LinkMonitor(const LinkMonitor&) = delete;
  LinkMonitor& operator=(const LinkMonitor&) = delete;

  StreamMonitor& rx() noexcept { return rx_; }
  const StreamMonitor& rx() const noexcept { return rx_; }

  // Echo thread. Skips echoes of another session and repeats of the last echoed seq (the
  // robot echoes the command its loop used last, so one command is echoed several times).
  // Returns true when the echo was used.
  bool on_echo(std::uint64_t echo_session_id, std::uint32_t echo_seq, const EchoStamps& stamps,
               std::int64_t receive_mono_ns) noexcept;
  void refresh_echo_summaries() noexcept;
  // At exit, once no listener or loop calls can come: all summaries (arrival, use, echo) exact.
  void refresh_summaries() noexcept {
    rx_.refresh_arrival_summaries();
    rx_.refresh_use_summaries();
    refresh_echo_summaries();
  }

  // Offset writer on the side without an echo.
  void adopt_peer_clock_offset(bool valid, double peer_reported_offset_ms) noexcept;

  // Totals from Fast DDS status callbacks (e.g. RequestedDeadlineMissedStatus::total_count).
  void note_deadline_missed(std::uint32_t total_count) noexcept {
    deadline_missed_.store(total_count, std::memory_order_relaxed);
  }
  void note_liveliness_lost(std::uint32_t total_count) noexcept {
    liveliness_lost_.store(total_count, std::memory_order_relaxed);
  }

  LinkSnapshot snapshot() const noexcept;
  LinkReport report() const noexcept;

 private:
  void publish_echo(std::int64_t mono_ns, bool summaries) noexcept;

  const LinkMonitorConfig config_;
  const LinkSide side_;
  const std::uint64_t own_session_id_;
  StreamMonitor rx_;
  // Echo side.
  RttEstimator rtt_;
  bool echo_seen_ = false;
  std::uint64_t last_echo_session_ = 0;
  std::uint32_t last_echo_seq_ = 0;
  std::int64_t echo_summary_mono_ns_ = 0;
  std::int64_t last_echo_mono_ns_ = 0;
  EchoStats echo_{};
  LatestSlot<EchoStats> echo_out_;
  std::atomic<std::uint32_t> deadline_missed_{0};
  std::atomic<std::uint32_t> liveliness_lost_{0};
};

}  // namespace satyrr::link
