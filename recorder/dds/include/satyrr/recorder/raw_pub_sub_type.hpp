#pragma once
// A generated PubSubType that hands over a sample's serialised bytes instead of decoding
// them: its data type is a RecordSample (record_sample.hpp), filled by a memcpy of the
// SerializedPayload_t (encapsulation header included). Why raw and not "take with the
// generated type and serialise again": the bag then holds exactly the bytes that were on the
// wire (a sample that a newer or broken writer made is kept, not lost in decoding; nothing
// is re-encoded differently), and the listener does one copy and no decode. The type name,
// maximum size and key handling are the generated type's, so it matches the project's
// writers; a keyed type's key (the hello topic's) is computed by decoding with the
// generated type, only when Fast DDS asks for it.
#include <fastdds/rtps/common/SerializedPayload.h>

#include <cstring>
#include <functional>

#include "satyrr/recorder/record_sample.hpp"

namespace satyrr::recorder {

template <typename PubSubType>
class RawPubSubType : public PubSubType {
 public:
  using Generated = typename PubSubType::type;

  bool serialize(void* data, eprosima::fastrtps::rtps::SerializedPayload_t* payload) override {
    const auto* s = static_cast<const RecordSample*>(data);
    if (s->size > payload->max_size || s->size < 4) return false;
    std::memcpy(payload->data, s->data, s->size);
    payload->length = s->size;
    payload->encapsulation = s->data[1] == 0 ? CDR_BE : CDR_LE;
    return true;
  }
  bool deserialize(eprosima::fastrtps::rtps::SerializedPayload_t* payload, void* data) override {
    auto* s = static_cast<RecordSample*>(data);
    if (payload->length > kMaxSampleBytes) return false;
    std::memcpy(s->data, payload->data, payload->length);
    s->size = static_cast<std::uint16_t>(payload->length);
    return true;
  }
  std::function<uint32_t()> getSerializedSizeProvider(void* data) override {
    return [data]() -> uint32_t { return static_cast<const RecordSample*>(data)->size; };
  }
  bool getKey(void* data, eprosima::fastrtps::rtps::InstanceHandle_t* handle,
              bool force_md5 = false) override {
    if (!this->m_isGetKeyDefined) return false;
    const auto* s = static_cast<const RecordSample*>(data);
    eprosima::fastrtps::rtps::SerializedPayload_t payload(s->size);
    std::memcpy(payload.data, s->data, s->size);
    payload.length = s->size;
    Generated decoded;
    if (!PubSubType::deserialize(&payload, &decoded)) return false;
    return PubSubType::getKey(&decoded, handle, force_md5);
  }
  void* createData() override { return new RecordSample(); }
  void deleteData(void* data) override { delete static_cast<RecordSample*>(data); }
};

}  // namespace satyrr::recorder
