#pragma once
// A generated PubSubType whose deserialize() counts its failures: a sample whose bytes do
// not decode as the type (a foreign build that kept a type name across a layout change, a
// corrupted payload) is counted and dropped, never a crash. fastddsgen's deserialize()
// returns false on fastcdr's NotEnoughMemoryException only; any other exception from
// fastcdr is caught here too (counted, false). Runs on the DDS listener / receive threads;
// the counter is the caller's (Participant keeps one per topic).
#include <fastdds/rtps/common/SerializedPayload.h>

#include <atomic>
#include <cstdint>

namespace satyrr::dds {

template <typename PubSubType>
class CountingPubSubType : public PubSubType {
 public:
  explicit CountingPubSubType(std::atomic<std::uint64_t>* failures) : failures_(failures) {}

  bool deserialize(eprosima::fastrtps::rtps::SerializedPayload_t* payload, void* data) override {
    bool ok = false;
    try {
      ok = PubSubType::deserialize(payload, data);
    } catch (...) {
      ok = false;
    }
    if (!ok) failures_->fetch_add(1, std::memory_order_relaxed);
    return ok;
  }

 private:
  std::atomic<std::uint64_t>* failures_;
};

}  // namespace satyrr::dds
