#pragma once
// What `satyrr_bag info` prints: per topic the count, rate, first/last reception, and the
// gaps in its StreamHeader sequence numbers (per writer session: a new session restarts at
// 1 and is no gap; samples before the first one received are not counted, only holes
// between received ones), decoded by the bag's own stored definitions.
#include <cstdint>
#include <string>
#include <vector>

#include "satyrr/recorder/bag_reader.hpp"

namespace satyrr::recorder {

struct TopicInfo {
  std::string name;
  std::string type;
  std::uint64_t count = 0;
  std::int64_t first_ns = 0;
  std::int64_t last_ns = 0;
  double rate_hz = 0.0;
  bool has_seq = false;            // the type has header.seq / header.session_id
  std::uint64_t sessions = 0;      // distinct header.session_id
  std::uint64_t seq_gaps = 0;      // missing sequence numbers between received ones
  std::uint64_t seq_gap_runs = 0;  // holes
  std::uint64_t out_of_order = 0;  // a seq not above the last one of its session
  std::uint64_t undecodable = 0;   // samples that did not decode by the stored definition
};

struct BagInfo {
  std::vector<std::string> files;
  std::int64_t start_ns = 0;
  std::int64_t end_ns = 0;
  std::uint64_t message_count = 0;
  std::vector<TopicInfo> topics;
};

// False and `error` when the bag cannot be read.
bool bag_info(const BagReader& bag, BagInfo& out, std::string& error);
std::string format_bag_info(const BagInfo& info);

}  // namespace satyrr::recorder
