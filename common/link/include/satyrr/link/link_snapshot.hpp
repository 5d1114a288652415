#pragma once
// Plain snapshot of the link monitor. LinkSnapshot maps 1:1 onto idl/LinkStats.idl
// (LatencySummary, StreamStats, LinkStats; the StreamHeader is filled by the publisher).
// LinkReport adds the lifetime totals of the histograms for the exit summary.
//
// Conventions: latencies in ms; clock_offset_ms = peer clock - own clock (NTP theta), so
// one_way = receive_stamp - peer_send_stamp + offset. loss_percent = lost / (received + lost).
#include <cstdint>

namespace satyrr::link {

enum class LinkSide : std::uint8_t { kHmi, kRobot };
enum class OneWayMethod : std::uint8_t { kNone, kSynchronisedClocks, kOffsetEstimate };

// Trivial (no member initialisers) so it can travel through LatestSlot: value-initialise it.
struct LatencySummary {
  bool valid;
  std::uint64_t count;
  double p50_ms;
  double p99_ms;
  double p999_ms;
  double max_ms;
};

struct StreamStats {
  std::uint64_t session_id = 0;
  std::uint64_t received = 0;
  std::uint64_t lost = 0;
  std::uint64_t superseded = 0;
  std::uint64_t reordered = 0;
  std::uint64_t duplicates = 0;
  std::uint64_t foreign_session = 0;
  std::uint64_t replayed = 0;
  std::uint64_t foreign_writer = 0;  // the current session from another DataWriter
  std::uint64_t implausible_seq =
      0;  // seq jumps beyond the stream's rate (seq_rate_hz, seq_margin)
  std::uint32_t max_loss_run = 0;
  double loss_percent_window = 0.0;
  double loss_percent_total = 0.0;
  LatencySummary one_way{};     // sliding window
  LatencySummary age_at_use{};  // sliding window
};

struct LinkSnapshot {
  LinkSide side = LinkSide::kHmi;
  StreamStats rx;
  LatencySummary rtt{};  // sliding window
  OneWayMethod one_way_method = OneWayMethod::kNone;
  bool clock_offset_valid = false;
  double clock_offset_ms = 0.0;
  std::uint32_t deadline_missed = 0;
  std::uint32_t liveliness_lost = 0;
};

// Not in the IDL: lifetime totals and bookkeeping for the exit summary.
struct LinkReport {
  LinkSnapshot window;
  LatencySummary one_way_total{};
  LatencySummary age_at_use_total{};
  LatencySummary rtt_total{};
  std::uint64_t session_changes = 0;
  std::uint64_t uses = 0;           // on_use calls with a sample
  std::uint64_t repeated_uses = 0;  // uses that found no new sample since the previous use
  std::uint64_t echoes = 0;         // distinct echoes used for RTT / offset
  std::uint64_t echoes_rejected = 0;
  std::int64_t last_arrival_mono_ns = 0;  // 0: nothing arrived
  std::int64_t last_use_mono_ns = 0;      // 0: never used
};

}  // namespace satyrr::link
