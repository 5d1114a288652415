#pragma once
// The run's wire messages as the trace keeps them (topic, CDR bytes, stamp), for the bag;
// nothing is kept unless the run keeps its trace. Harness only: it allocates per message.
#include <cstdint>
#include <span>
#include <utility>
#include <vector>

#include "satyrr/experiment/experiment_run.hpp"

namespace satyrr::experiment {

class WireLog {
 public:
  explicit WireLog(bool keep) : keep_(keep) {}
  bool keeps() const noexcept { return keep_; }
  void record(TraceTopic topic, std::span<const std::uint8_t> bytes, std::int64_t stamp_ns) {
    if (!keep_) return;
    wire_.emplace_back(topic, std::vector<std::uint8_t>(bytes.begin(), bytes.end()));
    stamp_ns_.push_back(stamp_ns);
  }
  void move_into(RunOutput& out) {
    out.wire = std::move(wire_);
    out.wire_stamp_ns = std::move(stamp_ns_);
  }

 private:
  bool keep_;
  std::vector<std::pair<TraceTopic, std::vector<std::uint8_t>>> wire_;
  std::vector<std::int64_t> stamp_ns_;
};

}  // namespace satyrr::experiment
