#include "satyrr/link/link_format.hpp"

#include <cinttypes>
#include <cstdio>

namespace satyrr::link {
namespace {

std::string printf_string(const char* fmt, auto... args) {
  char buf[512];
  const int n = std::snprintf(buf, sizeof buf, fmt, args...);
  return std::string(buf, static_cast<std::size_t>(n < 0 ? 0 : (n < 512 ? n : 511)));
}

std::string short_latency(const char* name, const LatencySummary& l) {
  if (!l.valid) return printf_string("%s -", name);
  return printf_string("%s p50 %.3f p99 %.3f max %.3f ms", name, l.p50_ms, l.p99_ms, l.max_ms);
}

std::string long_latency(const char* name, const LatencySummary& l) {
  if (!l.valid) return printf_string("  %-16s no samples\n", name);
  return printf_string("  %-16s n %" PRIu64 "  p50 %.3f  p99 %.3f  p99.9 %.3f  max %.3f ms\n", name,
                       l.count, l.p50_ms, l.p99_ms, l.p999_ms, l.max_ms);
}

const char* method_tag(OneWayMethod m) {
  switch (m) {
    case OneWayMethod::kSynchronisedClocks:
      return "sync";
    case OneWayMethod::kOffsetEstimate:
      return "offset";
    case OneWayMethod::kNone:
      break;
  }
  return "none";
}

}  // namespace

const char* to_string(LinkSide side) { return side == LinkSide::kHmi ? "hmi" : "robot"; }

const char* to_string(OneWayMethod method) {
  switch (method) {
    case OneWayMethod::kSynchronisedClocks:
      return "synchronised clocks";
    case OneWayMethod::kOffsetEstimate:
      return "offset estimate";
    case OneWayMethod::kNone:
      break;
  }
  return "none";
}

std::string format_status(const LinkSnapshot& s) {
  const StreamStats& r = s.rx;
  std::string line = printf_string(
      "link[%s] rx %" PRIu64 " lost %" PRIu64 " (w %.2f%% t %.2f%%) run %u reord %" PRIu64
      " dup %" PRIu64 " sup %" PRIu64 " foreign %" PRIu64 " replay %" PRIu64,
      to_string(s.side), r.received, r.lost, r.loss_percent_window, r.loss_percent_total,
      r.max_loss_run, r.reordered, r.duplicates, r.superseded, r.foreign_session, r.replayed);
  if (r.foreign_writer != 0 || r.implausible_seq != 0) {
    line +=
        printf_string(" fwriter %" PRIu64 " jump %" PRIu64, r.foreign_writer, r.implausible_seq);
  }
  line += " | " + short_latency((std::string("1way(") + method_tag(s.one_way_method) + ")").c_str(),
                                r.one_way);
  line += " | " + short_latency("age", r.age_at_use);
  line += " | " + short_latency("rtt", s.rtt);
  line += s.clock_offset_valid ? printf_string(" | off %+.3f ms", s.clock_offset_ms)
                               : std::string(" | off -");
  line += printf_string(" | dl %u ll %u", s.deadline_missed, s.liveliness_lost);
  return line;
}

std::string format_summary(const LinkReport& rep) {
  const LinkSnapshot& s = rep.window;
  const StreamStats& r = s.rx;
  std::string out = printf_string("link summary (%s side), session %016" PRIx64 ", %" PRIu64
                                  " session change(s)\n",
                                  to_string(s.side), r.session_id, rep.session_changes);
  out += printf_string("  received %" PRIu64 "  lost %" PRIu64
                       " (%.3f%% total, %.3f%% last window)"
                       "  max loss run %u\n",
                       r.received, r.lost, r.loss_percent_total, r.loss_percent_window,
                       r.max_loss_run);
  out += printf_string("  reordered %" PRIu64 "  duplicates %" PRIu64 "  foreign session %" PRIu64
                       "  replayed %" PRIu64 "  foreign writer %" PRIu64
                       "  implausible seq %" PRIu64 "\n",
                       r.reordered, r.duplicates, r.foreign_session, r.replayed, r.foreign_writer,
                       r.implausible_seq);
  out +=
      printf_string("  loop uses %" PRIu64 "  superseded %" PRIu64 "  repeated uses %" PRIu64 "\n",
                    rep.uses, r.superseded, rep.repeated_uses);
  out += printf_string("  one-way method: %s", to_string(s.one_way_method));
  out += s.clock_offset_valid
             ? printf_string(", clock offset (peer - own) %+.3f ms\n", s.clock_offset_ms)
             : std::string(", clock offset unknown\n");
  out += long_latency("one-way (total)", rep.one_way_total);
  out += long_latency("one-way (window)", r.one_way);
  out += long_latency("age at use (tot)", rep.age_at_use_total);
  out += long_latency("rtt (total)", rep.rtt_total);
  out += printf_string("  echoes used %" PRIu64 "  rejected %" PRIu64 "\n", rep.echoes,
                       rep.echoes_rejected);
  out += printf_string("  dds deadline missed %u  liveliness lost %u\n", s.deadline_missed,
                       s.liveliness_lost);
  return out;
}

}  // namespace satyrr::link
