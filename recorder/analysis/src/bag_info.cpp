#include "satyrr/recorder/bag_info.hpp"

#include <cinttypes>
#include <cstdio>
#include <cstdlib>
#include <map>
#include <sstream>

#include "satyrr/recorder/cdr_decoder.hpp"
#include "satyrr/recorder/idl_schema.hpp"

namespace satyrr::recorder {

namespace {

struct TopicDecoder {
  IdlSchema schema;
  bool decodable = false;
  std::size_t seq_col = 0;
  std::size_t session_col = 0;
  std::map<std::uint64_t, std::uint64_t> last_seq;  // session -> last seq
  std::vector<std::string> values;
};

}  // namespace

bool bag_info(const BagReader& bag, BagInfo& out, std::string& error) {
  out = {};
  out.files = bag.files();
  std::vector<TopicDecoder> dec(bag.topics().size());
  for (std::size_t i = 0; i < bag.topics().size(); ++i) {
    const auto& t = bag.topics()[i];
    TopicInfo ti;
    ti.name = t.name;
    ti.type = t.type;
    out.topics.push_back(ti);
    const std::string def = bag.definition(t.type);
    if (def.empty()) continue;
    try {
      dec[i].schema.add_ros2idl(def);
      const auto cols = cdr_columns(dec[i].schema, t.type);
      dec[i].decodable = true;
      for (std::size_t c = 0; c < cols.size(); ++c) {
        if (cols[c] == "header.seq") {
          dec[i].seq_col = c;
          out.topics[i].has_seq = true;
        }
        if (cols[c] == "header.session_id") dec[i].session_col = c;
      }
    } catch (const std::exception& e) {
      error = t.type + ": stored definition: " + e.what();
      return false;
    }
  }
  const bool ok = bag.for_each(
      [&](const BagMessage& m) {
        TopicInfo& ti = out.topics[m.topic];
        if (ti.count == 0) ti.first_ns = m.recv_stamp_ns;
        ti.last_ns = m.recv_stamp_ns;
        ++ti.count;
        if (out.message_count == 0 || m.recv_stamp_ns < out.start_ns)
          out.start_ns = m.recv_stamp_ns;
        if (m.recv_stamp_ns > out.end_ns) out.end_ns = m.recv_stamp_ns;
        ++out.message_count;
        TopicDecoder& d = dec[m.topic];
        if (!d.decodable) return true;
        if (!decode_cdr(d.schema, ti.type, m.data, m.size, d.values).ok) {
          ++ti.undecodable;
          return true;
        }
        if (!ti.has_seq) return true;
        const std::uint64_t session = std::strtoull(d.values[d.session_col].c_str(), nullptr, 10);
        const std::uint64_t seq = std::strtoull(d.values[d.seq_col].c_str(), nullptr, 10);
        auto it = d.last_seq.find(session);
        if (it == d.last_seq.end()) {
          d.last_seq[session] = seq;
          ++ti.sessions;
          return true;
        }
        if (seq <= it->second) {
          ++ti.out_of_order;
        } else {
          if (seq > it->second + 1) {
            ti.seq_gaps += seq - it->second - 1;
            ++ti.seq_gap_runs;
          }
          it->second = seq;
        }
        return true;
      },
      error);
  if (!ok) return false;
  for (auto& ti : out.topics) {
    const double span_s = static_cast<double>(ti.last_ns - ti.first_ns) * 1e-9;
    ti.rate_hz = (ti.count > 1 && span_s > 0.0) ? static_cast<double>(ti.count - 1) / span_s : 0.0;
  }
  return true;
}

std::string format_bag_info(const BagInfo& info) {
  std::ostringstream o;
  char b[256];
  const double duration_s = static_cast<double>(info.end_ns - info.start_ns) * 1e-9;
  o << "files:";
  for (const auto& f : info.files) o << " " << f;
  std::snprintf(b, sizeof b,
                "\nduration_s: %.3f\nstart_realtime_ns: %" PRId64 "\nmessages: %" PRIu64
                "\ntopics:\n",
                info.message_count ? duration_s : 0.0, info.start_ns, info.message_count);
  o << b;
  for (const auto& t : info.topics) {
    std::snprintf(b, sizeof b, "  %s:\n    type: %s\n    count: %" PRIu64 "\n    rate_hz: %.1f\n",
                  t.name.c_str(), t.type.c_str(), t.count, t.rate_hz);
    o << b;
    if (t.has_seq) {
      std::snprintf(b, sizeof b,
                    "    sessions: %" PRIu64 "\n    seq_gaps: %" PRIu64
                    "\n    seq_gap_runs: %" PRIu64 "\n    out_of_order: %" PRIu64 "\n",
                    t.sessions, t.seq_gaps, t.seq_gap_runs, t.out_of_order);
      o << b;
    } else {
      o << "    seq_gaps: n/a (no header.seq)\n";
    }
    if (t.undecodable) o << "    undecodable: " << t.undecodable << "\n";
  }
  return o.str();
}

}  // namespace satyrr::recorder
