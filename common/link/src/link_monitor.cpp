#include "satyrr/link/link_monitor.hpp"

#include <cmath>

namespace satyrr::link {
namespace {
// Setup: a config built in code is checked like a parsed one before any member uses it.
const LinkMonitorConfig& validated(const LinkMonitorConfig& c) {
  c.validate();
  return c;
}
}  // namespace

LinkMonitor::LinkMonitor(const LinkMonitorConfig& config, LinkSide side,
                         std::uint64_t own_session_id)
    : config_(validated(config)),
      side_(side),
      own_session_id_(own_session_id),
      rx_(config),
      rtt_(config.window_ns(), config.sub_windows, config.offset_filter_samples) {}

bool LinkMonitor::on_echo(std::uint64_t echo_session_id, std::uint32_t echo_seq,
                          const EchoStamps& stamps, std::int64_t receive_mono_ns) noexcept {
  if (own_session_id_ != 0 && echo_session_id != own_session_id_) return false;
  if (echo_seen_ && echo_session_id == last_echo_session_ && echo_seq == last_echo_seq_)
    return false;
  echo_seen_ = true;
  last_echo_session_ = echo_session_id;
  last_echo_seq_ = echo_seq;
  const RttSample s = rtt_.on_echo(stamps, receive_mono_ns);
  if (s.valid) rx_.set_clock_offset(rtt_.offset());
  last_echo_mono_ns_ = receive_mono_ns;
  const bool summaries = echo_.accepted + echo_.rejected == 0 ||
                         receive_mono_ns - echo_summary_mono_ns_ >= config_.publish_period_ns();
  publish_echo(receive_mono_ns, summaries);
  return s.valid;
}

void LinkMonitor::refresh_echo_summaries() noexcept { publish_echo(last_echo_mono_ns_, true); }

void LinkMonitor::publish_echo(std::int64_t mono_ns, bool summaries) noexcept {
  if (summaries) {
    echo_summary_mono_ns_ = mono_ns;
    rtt_.rtt().advance(mono_ns);
    echo_.rtt = rtt_.rtt().window_summary(config_.latency_min_samples);
    echo_.rtt_total = rtt_.rtt().total_summary();
  }
  echo_.accepted = rtt_.accepted();
  echo_.rejected = rtt_.rejected();
  echo_out_.write(echo_);
}

void LinkMonitor::adopt_peer_clock_offset(bool valid, double peer_reported_offset_ms) noexcept {
  ClockOffset off{};
  off.valid = valid && std::isfinite(peer_reported_offset_ms);
  off.peer_minus_local_ns = off.valid ? -std::llround(peer_reported_offset_ms * 1e6) : 0;
  rx_.set_clock_offset(off);
}

LinkSnapshot LinkMonitor::snapshot() const noexcept { return report().window; }

LinkReport LinkMonitor::report() const noexcept {
  const ArrivalStats a = rx_.arrival_stats();
  const UseStats u = rx_.use_stats();
  EchoStats e{};
  echo_out_.read(e);
  const ClockOffset off = rx_.clock_offset();

  LinkReport r;
  LinkSnapshot& s = r.window;
  s.side = side_;
  s.rx = stream_stats_from(a, u);
  s.rtt = e.rtt;
  s.one_way_method = a.one_way_method;
  s.clock_offset_valid = off.valid;
  s.clock_offset_ms = off.valid ? static_cast<double>(off.peer_minus_local_ns) * 1e-6 : 0.0;
  s.deadline_missed = deadline_missed_.load(std::memory_order_relaxed);
  s.liveliness_lost = liveliness_lost_.load(std::memory_order_relaxed);
  r.one_way_total = a.one_way_total;
  r.age_at_use_total = u.age_at_use_total;
  r.rtt_total = e.rtt_total;
  r.session_changes = a.session_changes;
  r.uses = u.uses;
  r.repeated_uses = u.repeated_uses;
  r.echoes = e.accepted;
  r.echoes_rejected = e.rejected;
  r.last_arrival_mono_ns = a.last_arrival_mono_ns;
  r.last_use_mono_ns = u.last_use_mono_ns;
  return r;
}

}  // namespace satyrr::link
