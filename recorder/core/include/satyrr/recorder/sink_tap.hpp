#pragma once
// A RecordTap behind the bottom layer's SampleSink (satyrr/common/sample_sink.hpp): how a
// component below the recorder (the hello exchange) feeds an agent's own recording.
#include <string>

#include "satyrr/common/sample_sink.hpp"
#include "satyrr/recorder/record_tap.hpp"

namespace satyrr::recorder {

template <typename PubSubType>
class SinkTap final : public SampleSink<typename PubSubType::type> {
 public:
  // Set-up only; throws like RecordTap.
  SinkTap(Recorder& rec, const std::string& topic_name) : tap_(rec, topic_name) {}
  bool record(const typename PubSubType::type& m, std::int64_t recv_stamp_ns,
              std::int64_t source_stamp_ns) noexcept override {
    return tap_.record(m, recv_stamp_ns, source_stamp_ns);
  }

 private:
  RecordTap<PubSubType> tap_;
};

}  // namespace satyrr::recorder
