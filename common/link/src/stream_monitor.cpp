#include "satyrr/link/stream_monitor.hpp"

#include <algorithm>

namespace satyrr::link {
namespace {
constexpr int kLaneReceived = 0;
constexpr int kLaneLost = 1;

double loss_percent(std::int64_t received, std::int64_t lost) {
  const std::int64_t l = std::max<std::int64_t>(lost, 0);
  const std::int64_t expected = std::max<std::int64_t>(received, 0) + l;
  return expected > 0 ? 100.0 * static_cast<double>(l) / static_cast<double>(expected) : 0.0;
}

// Setup: a config built in code is checked like a parsed one before any member uses it.
const LinkMonitorConfig& validated(const LinkMonitorConfig& c) {
  c.validate();
  return c;
}
}  // namespace

StreamMonitor::StreamMonitor(const LinkMonitorConfig& config)
    : config_(validated(config)),
      tracker_(config.replay_window),
      one_way_(config.window_ns(), config.sub_windows),
      loss_window_(config.window_ns(), config.sub_windows),
      age_(config.window_ns(), config.sub_windows) {
  method_ = config_.clocks_synchronised ? OneWayMethod::kSynchronisedClocks : OneWayMethod::kNone;
  arrival_.one_way_method = method_;
}

void StreamMonitor::adopt(std::uint64_t session_id, const WriterId& writer) noexcept {
  if (session_ != 0) ++session_changes_;
  session_ = session_id;
  writer_ = writer;
  tracker_.restart();
  current_session_.store(session_id, std::memory_order_relaxed);
}

void StreamMonitor::record_latency(const Arrival& a) noexcept {
  std::int64_t one_way_ns = a.receive_stamp_realtime_ns - a.send_stamp_realtime_ns;
  if (!config_.clocks_synchronised) {
    ClockOffset off{};
    if (offset_in_.read(off) == 0 || !off.valid) return;
    one_way_ns += off.peer_minus_local_ns;
    method_ = OneWayMethod::kOffsetEstimate;
  }
  one_way_.record(a.receive_mono_ns, one_way_ns);
}

// A new seq may advance over the highest by the margin plus what the stream's rate can
// send in the time since the highest arrived (older and equal seqs: the tracker's business).
bool StreamMonitor::plausible(const Arrival& a) const noexcept {
  if (!tracker_.started()) return true;
  const auto d = static_cast<std::int32_t>(a.seq - tracker_.highest());
  if (d <= 0) return true;
  const double since_s =
      static_cast<double>(std::max<std::int64_t>(a.receive_mono_ns - highest_mono_ns_, 0)) * 1e-9;
  return static_cast<double>(d) <=
         static_cast<double>(config_.seq_margin) + config_.seq_rate_hz * since_s;
}

ArrivalVerdict StreamMonitor::on_arrival(const Arrival& a) noexcept {
  ArrivalVerdict verdict = ArrivalVerdict::kUse;
  if (a.session_id == 0) {
    verdict = ArrivalVerdict::kForeignSession;
  } else if (a.session_id == session_) {
    if (!writer_.valid()) writer_ = a.writer;
    if (a.writer.valid() && a.writer != writer_)
      verdict = ArrivalVerdict::kForeignWriter;
    else if (!plausible(a))
      verdict = ArrivalVerdict::kImplausibleSeq;
  } else {
    const bool silent = session_ == 0 ||
                        (config_.session_silence_s > 0.0 &&
                         a.receive_mono_ns - session_last_mono_ns_ >= config_.session_silence_ns());
    const bool requested = requested_session_.load(std::memory_order_relaxed) == a.session_id;
    if (silent || requested) {
      adopt(a.session_id, a.writer);
      verdict = ArrivalVerdict::kUseNewSession;
    } else {
      verdict = ArrivalVerdict::kForeignSession;
    }
  }

  if (verdict == ArrivalVerdict::kForeignSession) {
    ++foreign_;
  } else if (verdict == ArrivalVerdict::kForeignWriter) {
    ++foreign_writer_;
  } else if (verdict == ArrivalVerdict::kImplausibleSeq) {
    ++implausible_;
  } else {
    session_last_mono_ns_ = a.receive_mono_ns;
    const std::uint64_t lost_before = tracker_.lost();
    const SeqEvent ev = tracker_.on_seq(a.seq);
    switch (ev) {
      case SeqEvent::kNew:
        highest_mono_ns_ = a.receive_mono_ns;
        break;
      case SeqEvent::kLate:
        verdict = ArrivalVerdict::kLate;
        break;
      case SeqEvent::kDuplicate:
        verdict = ArrivalVerdict::kDuplicate;
        break;
      case SeqEvent::kReplayed:
        verdict = ArrivalVerdict::kReplayed;
        break;
    }
    if (ev == SeqEvent::kNew || ev == SeqEvent::kLate) {
      loss_window_.add(a.receive_mono_ns, kLaneReceived, 1);
      const auto lost_delta =
          static_cast<std::int64_t>(tracker_.lost()) - static_cast<std::int64_t>(lost_before);
      if (lost_delta != 0) loss_window_.add(a.receive_mono_ns, kLaneLost, lost_delta);
      record_latency(a);
    }
  }
  publish_arrival(a.receive_mono_ns);
  return verdict;
}

void StreamMonitor::refresh_arrival_summaries() noexcept {
  arrival_summary_due_ = true;
  publish_arrival(arrival_.last_arrival_mono_ns);
}

void StreamMonitor::publish_arrival(std::int64_t mono_ns) noexcept {
  ArrivalStats& s = arrival_;
  if (arrival_summary_due_ || mono_ns - arrival_summary_mono_ns_ >= config_.publish_period_ns()) {
    arrival_summary_due_ = false;
    arrival_summary_mono_ns_ = mono_ns;
    one_way_.advance(mono_ns);
    s.one_way = one_way_.window_summary(config_.latency_min_samples);
    s.one_way_total = one_way_.total_summary();
    s.max_loss_run = tracker_.max_loss_run();
  }
  s.session_id = session_;
  s.received = tracker_.received();
  s.lost = tracker_.lost();
  s.reordered = tracker_.reordered();
  s.duplicates = tracker_.duplicates();
  s.replayed = tracker_.replayed();
  s.foreign_session = foreign_;
  s.foreign_writer = foreign_writer_;
  s.implausible_seq = implausible_;
  s.session_changes = session_changes_;
  s.one_way_method = method_;
  loss_window_.advance(mono_ns);
  s.loss_percent_window =
      loss_percent(loss_window_.sum(kLaneReceived), loss_window_.sum(kLaneLost));
  s.loss_percent_total =
      loss_percent(static_cast<std::int64_t>(s.received), static_cast<std::int64_t>(s.lost));
  s.last_arrival_mono_ns = mono_ns;
  arrival_out_.write(s);
}

void StreamMonitor::on_use(std::uint64_t write_count_seen, std::int64_t receive_mono_ns,
                           std::int64_t now_mono_ns) noexcept {
  if (write_count_seen == 0) return;
  ++use_.uses;
  if (write_count_seen > last_write_count_) {
    use_.superseded += write_count_seen - last_write_count_ - 1;
    last_write_count_ = write_count_seen;
  } else {
    ++use_.repeated_uses;
  }
  age_.record(now_mono_ns, now_mono_ns - receive_mono_ns);
  publish_use(now_mono_ns);
}

void StreamMonitor::refresh_use_summaries() noexcept {
  use_summary_due_ = true;
  publish_use(use_.last_use_mono_ns);
}

void StreamMonitor::publish_use(std::int64_t mono_ns) noexcept {
  if (use_summary_due_ || mono_ns - use_summary_mono_ns_ >= config_.publish_period_ns()) {
    use_summary_due_ = false;
    use_summary_mono_ns_ = mono_ns;
    age_.advance(mono_ns);
    use_.age_at_use = age_.window_summary();
    use_.age_at_use_total = age_.total_summary();
  }
  use_.last_use_mono_ns = mono_ns;
  use_out_.write(use_);
}

ArrivalStats StreamMonitor::arrival_stats() const noexcept {
  ArrivalStats s{};
  if (arrival_out_.read(s) == 0) {
    s.one_way_method =
        config_.clocks_synchronised ? OneWayMethod::kSynchronisedClocks : OneWayMethod::kNone;
  }
  return s;
}

UseStats StreamMonitor::use_stats() const noexcept {
  UseStats s{};
  use_out_.read(s);
  return s;
}

StreamStats StreamMonitor::snapshot() const noexcept {
  return stream_stats_from(arrival_stats(), use_stats());
}

StreamStats stream_stats_from(const ArrivalStats& a, const UseStats& u) noexcept {
  StreamStats s;
  s.session_id = a.session_id;
  s.received = a.received;
  s.lost = a.lost;
  s.superseded = u.superseded;
  s.reordered = a.reordered;
  s.duplicates = a.duplicates;
  s.foreign_session = a.foreign_session;
  s.replayed = a.replayed;
  s.foreign_writer = a.foreign_writer;
  s.implausible_seq = a.implausible_seq;
  s.max_loss_run = a.max_loss_run;
  s.loss_percent_window = a.loss_percent_window;
  s.loss_percent_total = a.loss_percent_total;
  s.one_way = a.one_way;
  s.age_at_use = u.age_at_use;
  return s;
}

}  // namespace satyrr::link
