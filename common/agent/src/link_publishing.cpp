#include "satyrr/agent/link_publishing.hpp"

#include <cstdio>
#include <fstream>

#include "satyrr/common/clock.hpp"

namespace satyrr::agent {
namespace {

void fill(const link::LatencySummary& s, satyrr::wire::LatencySummary& out) {
  out.valid(s.valid);
  out.count(s.count);
  out.p50_ms(s.p50_ms);
  out.p99_ms(s.p99_ms);
  out.p999_ms(s.p999_ms);
  out.max_ms(s.max_ms);
}

std::uint32_t to_msg(link::OneWayMethod m) {
  switch (m) {
    case link::OneWayMethod::kSynchronisedClocks:
      return satyrr::wire::ONE_WAY_METHOD_SYNCHRONISED_CLOCKS;
    case link::OneWayMethod::kOffsetEstimate:
      return satyrr::wire::ONE_WAY_METHOD_OFFSET_ESTIMATE;
    default:
      return satyrr::wire::ONE_WAY_METHOD_NONE;
  }
}

link::LatencySummary from_msg(const satyrr::wire::LatencySummary& m) {
  return {m.valid(), m.count(), m.p50_ms(), m.p99_ms(), m.p999_ms(), m.max_ms()};
}

link::OneWayMethod from_msg(std::uint32_t m) {
  switch (m) {
    case satyrr::wire::ONE_WAY_METHOD_SYNCHRONISED_CLOCKS:
      return link::OneWayMethod::kSynchronisedClocks;
    case satyrr::wire::ONE_WAY_METHOD_OFFSET_ESTIMATE:
      return link::OneWayMethod::kOffsetEstimate;
    default:
      return link::OneWayMethod::kNone;
  }
}

void emit(YAML::Emitter& out, const char* key, const link::LatencySummary& s) {
  out << YAML::Key << key << YAML::Value << YAML::Flow << YAML::BeginMap;
  out << YAML::Key << "valid" << YAML::Value << s.valid;
  out << YAML::Key << "count" << YAML::Value << s.count;
  out << YAML::Key << "p50_ms" << YAML::Value << s.p50_ms;
  out << YAML::Key << "p99_ms" << YAML::Value << s.p99_ms;
  out << YAML::Key << "p999_ms" << YAML::Value << s.p999_ms;
  out << YAML::Key << "max_ms" << YAML::Value << s.max_ms;
  out << YAML::EndMap;
}

}  // namespace

void fill_link_stats(const link::LinkSnapshot& s, satyrr::wire::LinkStats& out) {
  out.side(s.side == link::LinkSide::kHmi ? satyrr::wire::LINK_SIDE_HMI
                                          : satyrr::wire::LINK_SIDE_ROBOT);
  auto& rx = out.rx();
  rx.session_id(s.rx.session_id);
  rx.received(s.rx.received);
  rx.lost(s.rx.lost);
  rx.superseded(s.rx.superseded);
  rx.reordered(s.rx.reordered);
  rx.duplicates(s.rx.duplicates);
  rx.foreign_session(s.rx.foreign_session);
  rx.replayed(s.rx.replayed);
  rx.foreign_writer(s.rx.foreign_writer);
  rx.implausible_seq(s.rx.implausible_seq);
  rx.max_loss_run(s.rx.max_loss_run);
  rx.loss_percent_window(s.rx.loss_percent_window);
  rx.loss_percent_total(s.rx.loss_percent_total);
  fill(s.rx.one_way, rx.one_way());
  fill(s.rx.age_at_use, rx.age_at_use());
  fill(s.rtt, out.rtt());
  out.one_way_method(to_msg(s.one_way_method));
  out.clock_offset_valid(s.clock_offset_valid);
  out.clock_offset_ms(s.clock_offset_ms);
  out.deadline_missed(s.deadline_missed);
  out.liveliness_lost(s.liveliness_lost);
}

link::LinkSnapshot link_snapshot_of(const satyrr::wire::LinkStats& m) {
  link::LinkSnapshot s;
  s.side = m.side() == satyrr::wire::LINK_SIDE_HMI ? link::LinkSide::kHmi : link::LinkSide::kRobot;
  const auto& rx = m.rx();
  s.rx.session_id = rx.session_id();
  s.rx.received = rx.received();
  s.rx.lost = rx.lost();
  s.rx.superseded = rx.superseded();
  s.rx.reordered = rx.reordered();
  s.rx.duplicates = rx.duplicates();
  s.rx.foreign_session = rx.foreign_session();
  s.rx.replayed = rx.replayed();
  s.rx.max_loss_run = rx.max_loss_run();
  s.rx.loss_percent_window = rx.loss_percent_window();
  s.rx.loss_percent_total = rx.loss_percent_total();
  s.rx.one_way = from_msg(rx.one_way());
  s.rx.age_at_use = from_msg(rx.age_at_use());
  s.rtt = from_msg(m.rtt());
  s.one_way_method = from_msg(m.one_way_method());
  s.clock_offset_valid = m.clock_offset_valid();
  s.clock_offset_ms = m.clock_offset_ms();
  s.deadline_missed = m.deadline_missed();
  s.liveliness_lost = m.liveliness_lost();
  return s;
}

void PeerLinkTracker::on_link_stats(const satyrr::wire::LinkStats& m,
                                    std::int64_t rx_mono_ns) noexcept {
  last_.snapshot = link_snapshot_of(m);
  last_.rx_mono_ns = rx_mono_ns;
  ++last_.samples;
  slot_.write(last_);
}

PeerLinkView PeerLinkTracker::view() const noexcept {
  PeerLinkView v{};
  slot_.read(v);
  return v;
}

LinkBrief peer_link_brief(const PeerLinkView& v, std::int64_t now_mono_ns) {
  if (v.samples == 0) return LinkBrief{};
  LinkBrief b = brief_of(v.snapshot);
  b.stale = static_cast<double>(now_mono_ns - v.rx_mono_ns) * 1e-9 > kPeerLinkStaleS;
  return b;
}

void emit_peer_link(YAML::Emitter& out, const PeerLinkView& v) {
  const auto& s = v.snapshot;
  out << YAML::BeginMap;
  out << YAML::Key << "link_stats_received" << YAML::Value << v.samples;
  out << YAML::Key << "received" << YAML::Value << s.rx.received;
  out << YAML::Key << "lost" << YAML::Value << s.rx.lost;
  out << YAML::Key << "loss_percent_total" << YAML::Value << s.rx.loss_percent_total;
  out << YAML::Key << "loss_percent_window" << YAML::Value << s.rx.loss_percent_window;
  out << YAML::Key << "max_loss_run" << YAML::Value << s.rx.max_loss_run;
  emit(out, "one_way", s.rx.one_way);
  emit(out, "age_at_use", s.rx.age_at_use);
  emit(out, "rtt", s.rtt);
  out << YAML::EndMap;
}

void emit_link_report(YAML::Emitter& out, const link::LinkReport& r) {
  const auto& w = r.window;
  out << YAML::BeginMap;
  out << YAML::Key << "session_id" << YAML::Value << w.rx.session_id;
  out << YAML::Key << "received" << YAML::Value << w.rx.received;
  out << YAML::Key << "lost" << YAML::Value << w.rx.lost;
  out << YAML::Key << "superseded" << YAML::Value << w.rx.superseded;
  out << YAML::Key << "reordered" << YAML::Value << w.rx.reordered;
  out << YAML::Key << "duplicates" << YAML::Value << w.rx.duplicates;
  out << YAML::Key << "foreign_session" << YAML::Value << w.rx.foreign_session;
  out << YAML::Key << "replayed" << YAML::Value << w.rx.replayed;
  out << YAML::Key << "foreign_writer" << YAML::Value << w.rx.foreign_writer;
  out << YAML::Key << "implausible_seq" << YAML::Value << w.rx.implausible_seq;
  out << YAML::Key << "max_loss_run" << YAML::Value << w.rx.max_loss_run;
  out << YAML::Key << "loss_percent_total" << YAML::Value << w.rx.loss_percent_total;
  out << YAML::Key << "loss_percent_window" << YAML::Value << w.rx.loss_percent_window;
  out << YAML::Key << "session_changes" << YAML::Value << r.session_changes;
  out << YAML::Key << "one_way_method" << YAML::Value
      << (w.one_way_method == link::OneWayMethod::kSynchronisedClocks ? "synchronised_clocks"
          : w.one_way_method == link::OneWayMethod::kOffsetEstimate   ? "offset_estimate"
                                                                      : "none");
  out << YAML::Key << "clock_offset_valid" << YAML::Value << w.clock_offset_valid;
  out << YAML::Key << "clock_offset_ms" << YAML::Value << w.clock_offset_ms;
  emit(out, "one_way_total", r.one_way_total);
  emit(out, "age_at_use_total", r.age_at_use_total);
  emit(out, "rtt_total", r.rtt_total);
  out << YAML::Key << "echoes" << YAML::Value << r.echoes;
  out << YAML::Key << "deadline_missed" << YAML::Value << w.deadline_missed;
  out << YAML::Key << "liveliness_lost" << YAML::Value << w.liveliness_lost;
  out << YAML::EndMap;
}

void emit_loop_stats(YAML::Emitter& out, const LoopStats& st, double rate_hz) {
  auto us = [](std::int64_t ns) { return static_cast<double>(ns) / 1e3; };
  out << YAML::BeginMap;
  out << YAML::Key << "rate_hz" << YAML::Value << rate_hz;
  out << YAML::Key << "cycles" << YAML::Value << st.cycles;
  out << YAML::Key << "overruns" << YAML::Value << st.overruns;
  out << YAML::Key << "lateness_us_p50" << YAML::Value << us(st.lateness_ns.quantile(0.5));
  out << YAML::Key << "lateness_us_p99" << YAML::Value << us(st.lateness_ns.quantile(0.99));
  out << YAML::Key << "lateness_us_max" << YAML::Value << us(st.lateness_ns.max());
  out << YAML::Key << "step_us_p50" << YAML::Value << us(st.step_ns.quantile(0.5));
  out << YAML::Key << "step_us_p99" << YAML::Value << us(st.step_ns.quantile(0.99));
  out << YAML::EndMap;
}

void write_summary(const YAML::Emitter& summary, const std::string& path) {
  std::printf("%s\n", summary.c_str());
  if (!path.empty()) {
    std::ofstream f(path);
    f << summary.c_str() << "\n";
    if (!f) std::fprintf(stderr, "cannot write the summary file %s\n", path.c_str());
  }
}

void stamp_header(satyrr::wire::StreamHeader& h, std::uint64_t session_id, std::uint32_t& seq) {
  h.session_id(session_id);
  h.seq(++seq);
  const std::int64_t now = realtime_now_ns();
  h.sample_stamp_realtime_ns(now);
  h.send_stamp_realtime_ns(now);
}

void publish_link_stats(link::LinkMonitor& monitor, std::uint32_t deadline_missed,
                        std::uint32_t liveliness_lost, std::uint64_t session_id, std::uint32_t& seq,
                        satyrr::wire::LinkStats& msg, eprosima::fastdds::dds::DataWriter& writer) {
  monitor.note_deadline_missed(deadline_missed);
  monitor.note_liveliness_lost(liveliness_lost);
  fill_link_stats(monitor.snapshot(), msg);
  stamp_header(msg.header(), session_id, seq);
  writer.write(&msg);
}

}  // namespace satyrr::agent
