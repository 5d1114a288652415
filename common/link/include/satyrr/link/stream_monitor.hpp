#pragma once
// Link monitor of one received stream: counted at arrival in the DDS listener, plus the
// loop's view (superseded samples, age at use).
//
// Threading contract (no locks, no allocation, no throw after construction):
//  - Arrival thread (exactly one, the stream's DDS listener): on_arrival(),
//    refresh_arrival_summaries().
//  - Loop thread (exactly one): on_use(), refresh_use_summaries().
//  - Any ONE thread: set_clock_offset() (on the HMI the RobotState listener via
//    LinkMonitor::on_echo; on the robot the LinkStats listener).
//  - Any thread: request_session(), current_session(), snapshot(), *_stats().
// Each side owns its state and publishes a plain struct through satyrr::LatestSlot after
// every call (counters exact as of that call); histogram summaries and max_loss_run are
// recomputed at most every publish_period_s (of the side's own stamps), so they lag by up
// to that period. When a side stops being called its published state freezes: the stamps
// last_arrival_mono_ns / last_use_mono_ns tell a reader how old it is. A gap on the wire
// becomes "lost" only when a later sample reveals it.
//
// Sessions: the first sample with a non-zero session id is adopted. A sample of another
// session is counted as foreign_session and not used, unless the current session has been
// silent for session_silence_s (> 0) or the session was requested with request_session();
// then it is adopted (verdict kUseNewSession) and the sequence space restarts; counters
// accumulate over sessions.
//
// Writers: the stream is (session, writer). A sample of the current session from another
// DataWriter (Arrival::writer, when both are valid) is counted as foreign_writer and not
// used: it never advances the session's highest seq nor refreshes its silence timer, so a
// second participant that copies the session id cannot make the real writer's samples look
// replayed. A session belongs to the writer it was adopted with (a session id is a process's,
// so it legitimately has one writer); the silence rule adopts other sessions, never another
// writer of the current one.
//
// Sequence plausibility: a new seq of the current session may advance over the highest by at
// most seq_margin + seq_rate_hz * (time since the highest arrived); more is counted as
// implausible_seq and not used (a jump of 100 000 within a millisecond). After a blackout the
// allowance has grown with the silence, so the real stream's next sample passes.
//
// One-way latency = receive_stamp - send_stamp (+ peer_minus_local offset), recorded for
// every sample of the current session that is new or late: directly when
// clocks_synchronised, else with the latest ClockOffset from set_clock_offset(), else not
// at all (method kNone). Negative values (offset error) are recorded as 0.
#include <atomic>
#include <cstdint>

#include "satyrr/common/latest_slot.hpp"
#include "satyrr/common/writer_id.hpp"
#include "satyrr/link/link_monitor_config.hpp"
#include "satyrr/link/link_snapshot.hpp"
#include "satyrr/link/rtt_estimator.hpp"
#include "satyrr/link/sequence_tracker.hpp"
#include "satyrr/link/windowed_histogram.hpp"

namespace satyrr::link {

struct Arrival {
  std::uint64_t session_id = 0;
  std::uint32_t seq = 0;
  std::int64_t sample_stamp_realtime_ns = 0;
  std::int64_t send_stamp_realtime_ns = 0;     // sender's clock
  std::int64_t receive_stamp_realtime_ns = 0;  // DDS SampleInfo reception timestamp, our clock
  std::int64_t receive_mono_ns = 0;            // our CLOCK_MONOTONIC at the listener
  WriterId writer;                             // the DataWriter (invalid: unknown, not checked)
};

enum class ArrivalVerdict : std::uint8_t {
  kUse,             // newest sample of the current session: write it to the latest slot
  kUseNewSession,   // first sample of a newly adopted session: reset per-session state, use it
  kLate,            // reordered (older than the newest): counted, do not overwrite newer data
  kDuplicate,       // counted, not used
  kReplayed,        // seq older than the replay window: counted, not used
  kForeignSession,  // another (or zero) session id: counted, not used
  kForeignWriter,   // the current session from another DataWriter: counted, not used
  kImplausibleSeq,  // a seq jump the stream's rate cannot explain: counted, not used
};

constexpr bool should_use(ArrivalVerdict v) {
  return v == ArrivalVerdict::kUse || v == ArrivalVerdict::kUseNewSession;
}

// What the arrival thread publishes (trivial for LatestSlot: value-initialise it).
struct ArrivalStats {
  std::uint64_t session_id;
  std::uint64_t received;
  std::uint64_t lost;
  std::uint64_t reordered;
  std::uint64_t duplicates;
  std::uint64_t foreign_session;
  std::uint64_t replayed;
  std::uint64_t foreign_writer;
  std::uint64_t implausible_seq;
  std::uint64_t session_changes;
  std::uint32_t max_loss_run;
  OneWayMethod one_way_method;
  double loss_percent_window;
  double loss_percent_total;
  LatencySummary one_way;
  LatencySummary one_way_total;
  std::int64_t last_arrival_mono_ns;
};

// What the loop thread publishes (trivial: value-initialise it).
struct UseStats {
  std::uint64_t superseded;
  std::uint64_t uses;
  std::uint64_t repeated_uses;
  LatencySummary age_at_use;
  LatencySummary age_at_use_total;
  std::int64_t last_use_mono_ns;
};

// The IDL's StreamStats from the two sides' published stats.
StreamStats stream_stats_from(const ArrivalStats& a, const UseStats& u) noexcept;

class StreamMonitor {
 public:
  // Throws std::invalid_argument when config.validate() does.
  explicit StreamMonitor(const LinkMonitorConfig& config);
  StreamMonitor(const StreamMonitor&) = delete;
  StreamMonitor& operator=(const StreamMonitor&) = delete;

  // Arrival thread.
  ArrivalVerdict on_arrival(const Arrival& a) noexcept;
  void refresh_arrival_summaries() noexcept;

  // Loop thread. write_count_seen: LatestSlot::read()'s return for the sample being used
  // (0 = nothing written yet: ignored); receive_mono_ns: that sample's Arrival stamp.
  // superseded += write_count_seen - previous - 1; age = now - receive_mono_ns.
  void on_use(std::uint64_t write_count_seen, std::int64_t receive_mono_ns,
              std::int64_t now_mono_ns) noexcept;
  void refresh_use_summaries() noexcept;

  // Single writer (see contract). Ignored when clocks_synchronised.
  void set_clock_offset(const ClockOffset& offset) noexcept { offset_in_.write(offset); }
  // Any thread: the offset last set (invalid when none).
  ClockOffset clock_offset() const noexcept {
    ClockOffset off{};
    offset_in_.read(off);
    return off;
  }
  // Arrival thread: the writer the current session was adopted with (invalid: none yet).
  const WriterId& current_writer() const noexcept { return writer_; }
  // Any thread: adopt `session_id` at its next sample, whatever the silence rule says.
  void request_session(std::uint64_t session_id) noexcept {
    requested_session_.store(session_id, std::memory_order_relaxed);
  }
  std::uint64_t current_session() const noexcept {
    return current_session_.load(std::memory_order_relaxed);
  }

  // Any thread.
  ArrivalStats arrival_stats() const noexcept;
  UseStats use_stats() const noexcept;
  StreamStats snapshot() const noexcept;

 private:
  void adopt(std::uint64_t session_id, const WriterId& writer) noexcept;
  bool plausible(const Arrival& a) const noexcept;
  void record_latency(const Arrival& a) noexcept;
  void publish_arrival(std::int64_t mono_ns) noexcept;
  void publish_use(std::int64_t mono_ns) noexcept;

  const LinkMonitorConfig config_;
  // Arrival side.
  SequenceTracker tracker_;
  WindowedHistogram one_way_;
  WindowedCounts loss_window_;  // lane 0 received, lane 1 lost
  std::uint64_t session_ = 0;
  std::int64_t session_last_mono_ns_ = 0;
  std::uint64_t foreign_ = 0;
  WriterId writer_;
  std::int64_t highest_mono_ns_ = 0;  // arrival of the session's highest seq
  std::uint64_t foreign_writer_ = 0;
  std::uint64_t implausible_ = 0;
  std::uint64_t session_changes_ = 0;
  OneWayMethod method_ = OneWayMethod::kNone;
  std::int64_t arrival_summary_mono_ns_ = 0;
  bool arrival_summary_due_ = true;
  ArrivalStats arrival_{};
  // Loop side.
  WindowedHistogram age_;
  std::uint64_t last_write_count_ = 0;
  std::int64_t use_summary_mono_ns_ = 0;
  bool use_summary_due_ = true;
  UseStats use_{};
  // Handover.
  LatestSlot<ClockOffset> offset_in_;
  std::atomic<std::uint64_t> requested_session_{0};
  std::atomic<std::uint64_t> current_session_{0};
  LatestSlot<ArrivalStats> arrival_out_;
  LatestSlot<UseStats> use_out_;
};

}  // namespace satyrr::link
