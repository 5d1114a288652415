#pragma once
// Serialises the generated types into CDR bytes (with the encapsulation header, what a
// DataWriter sends) and back, through their Fast DDS PubSubTypes; one preallocated payload.
#include <fastdds/rtps/common/SerializedPayload.h>

#include <cstdint>
#include <cstring>
#include <span>

namespace satyrr::experiment {

template <class PubSubType, class Msg>
class WireCodec {
 public:
  WireCodec() : payload_(4096) {}
  std::span<const std::uint8_t> encode(Msg& m) {
    payload_.length = 0;
    payload_.pos = 0;
    type_.serialize(&m, &payload_);
    return {payload_.data, payload_.length};
  }
  bool decode(std::span<const std::uint8_t> bytes, Msg& m) {
    std::memcpy(payload_.data, bytes.data(), bytes.size());
    payload_.length = static_cast<std::uint32_t>(bytes.size());
    payload_.pos = 0;
    return type_.deserialize(&payload_, &m);
  }

 private:
  PubSubType type_;
  eprosima::fastrtps::rtps::SerializedPayload_t payload_;
};

}  // namespace satyrr::experiment
