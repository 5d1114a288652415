#pragma once
// An agent's own recording, fed by its DDS edge: one RecordTap per (topic, producer thread),
// e.g. the loop thread's RobotState writes or one reader's listener. record() serialises the
// sample with the generated type (its serialize(), the code the generated PubSubType's
// serialize runs, so the bytes are what goes on the wire: encapsulation header + plain CDR)
// straight into a fixed RecordSample slot through a fastcdr FastBuffer over the slot's bytes,
// and pushes it into the tap's own SPSC ring of a Recorder: no allocation, no lock, no
// system call (record_tap_serialises_without_allocation_test). A default-made tap is off:
// record() is one null-pointer check, so an agent that does not record pays nothing more.
// The stamps: for a sample the agent publishes, its write time (header send stamp) as both
// reception and source stamp; for one it receives, SampleInfo's reception and source stamps.
#include <fastcdr/Cdr.h>
#include <fastcdr/FastBuffer.h>
#include <fastcdr/exceptions/Exception.h>

#include <cstdint>
#include <stdexcept>
#include <string>

#include "satyrr/recorder/record_sample.hpp"
#include "satyrr/recorder/recorder.hpp"

namespace satyrr::recorder {

template <typename PubSubType>
class RecordTap {
 public:
  using Msg = typename PubSubType::type;

  RecordTap() = default;  // off
  // Set-up only, before rec.start() (a ring of its own: Recorder::add_producer). Throws
  // std::logic_error when `rec` has no topic `topic_name` or the type may not fit a slot.
  RecordTap(Recorder& rec, const std::string& topic_name) : rec_(&rec), ring_(&rec.add_producer()) {
    const int t = rec.topic_index(topic_name);
    if (t < 0) throw std::logic_error("recorder: no topic " + topic_name + " in this recording");
    if (Msg::getMaxCdrSerializedSize(0) + 4 > kMaxSampleBytes) {
      throw std::logic_error("recorder: " + topic_name + "'s type may not fit a record slot");
    }
    slot_.topic = static_cast<std::uint16_t>(t);
  }

  bool on() const noexcept { return ring_ != nullptr; }

  // The tap's one producer thread. False when off, or the sample was dropped (counted by the
  // Recorder: ring full, recording stopped; a sample over the slot, impossible by the bound
  // checked at set-up, is not pushed).
  bool record(const Msg& m, std::int64_t recv_stamp_ns, std::int64_t source_stamp_ns) noexcept {
    if (ring_ == nullptr) return false;
    eprosima::fastcdr::FastBuffer buffer(reinterpret_cast<char*>(slot_.data), kMaxSampleBytes);
    eprosima::fastcdr::Cdr ser(buffer, eprosima::fastcdr::Cdr::DEFAULT_ENDIAN,
                               eprosima::fastcdr::Cdr::DDS_CDR);
    try {
      ser.serialize_encapsulation();
      m.serialize(ser);
    } catch (const eprosima::fastcdr::exception::Exception&) {
      return false;
    }
    slot_.size = static_cast<std::uint16_t>(ser.getSerializedDataLength());
    slot_.recv_stamp_ns = recv_stamp_ns;
    slot_.source_stamp_ns = source_stamp_ns;
    return rec_->push(*ring_, slot_);
  }

 private:
  Recorder* rec_ = nullptr;
  RecordRing* ring_ = nullptr;
  RecordSample slot_{};
};

}  // namespace satyrr::recorder
