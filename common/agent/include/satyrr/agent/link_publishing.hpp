#pragma once
// Edges between the link monitor's plain structs and the outside: the LinkStats DDS message
// and the YAML exit summary. Status thread only (allocation is fine there).
#include <satyrr_msgs/LinkStats.h>
#include <yaml-cpp/yaml.h>

#include <fastdds/dds/publisher/DataWriter.hpp>
#include <satyrr_msgs/wire.hpp>

#include "satyrr/agent/status_line.hpp"
#include "satyrr/common/latest_slot.hpp"
#include "satyrr/common/loop_timer.hpp"
#include "satyrr/link/link_monitor.hpp"
#include "satyrr/link/link_snapshot.hpp"

namespace satyrr::agent {

void fill_link_stats(const link::LinkSnapshot& s, satyrr::wire::LinkStats& out);
// The reverse: a peer's LinkStats (what it measured of the stream it receives) as a snapshot.
link::LinkSnapshot link_snapshot_of(const satyrr::wire::LinkStats& m);

// The peer's view of the link (its newest LinkStats), taken at arrival on a listener thread
// and read by the status thread through a LatestSlot. Trivially copyable.
struct PeerLinkView {
  link::LinkSnapshot snapshot;
  std::int64_t rx_mono_ns = 0;  // 0: none arrived
  std::uint64_t samples = 0;
};
// The peer's LinkStats kept as its view: on_link_stats() on the LinkStats listener thread
// (the only writer), view() from any thread (a zero view until one arrived).
class PeerLinkTracker {
 public:
  void on_link_stats(const satyrr::wire::LinkStats& m, std::int64_t rx_mono_ns) noexcept;
  PeerLinkView view() const noexcept;

 private:
  PeerLinkView last_{};
  LatestSlot<PeerLinkView> slot_;
};
// Older than this, the peer's view is marked stale (LinkStats come at the peer's
// loop.status_rate_hz, >= 0.2 Hz).
inline constexpr double kPeerLinkStaleS = 6.0;
// Status line: the peer's view as a LinkBrief (stale when older than kPeerLinkStaleS).
LinkBrief peer_link_brief(const PeerLinkView& v, std::int64_t now_mono_ns);
// Summary: the peer's view as a YAML map value {received_link_stats, loss..., one_way, rtt}.
void emit_peer_link(YAML::Emitter& out, const PeerLinkView& v);
// Emits the report as a YAML map value (the caller has written the key).
void emit_link_report(YAML::Emitter& out, const link::LinkReport& r);
// Emits a loop's timing as a YAML map value (rate, cycles, overruns, lateness, step time).
void emit_loop_stats(YAML::Emitter& out, const LoopStats& st, double rate_hz);

// Prints the exit summary and, when `path` is not empty, writes it there too.
void write_summary(const YAML::Emitter& summary, const std::string& path);

// Stamps a stream header: session, next sequence number, sample and send time = now.
void stamp_header(satyrr::wire::StreamHeader& h, std::uint64_t session_id, std::uint32_t& seq);

// Status thread: Fast DDS's own signals into the monitor, then its snapshot on LinkStats.
void publish_link_stats(link::LinkMonitor& monitor, std::uint32_t deadline_missed,
                        std::uint32_t liveliness_lost, std::uint64_t session_id, std::uint32_t& seq,
                        satyrr::wire::LinkStats& msg, eprosima::fastdds::dds::DataWriter& writer);

}  // namespace satyrr::agent
