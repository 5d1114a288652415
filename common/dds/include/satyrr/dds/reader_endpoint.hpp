#pragma once
// A subscribed topic as one object: the topic, a SampleListener with the handler, and the
// DataReader with the endpoint QoS of an XML profile. Setup only (may throw like
// Participant). The listener outlives the reader: destroy the Participant first.
#include <memory>
#include <string>

#include "satyrr/dds/participant.hpp"
#include "satyrr/dds/sample_listener.hpp"

namespace satyrr::dds {

template <typename PubSubType>
class ReaderEndpoint {
 public:
  using Msg = typename PubSubType::type;
  using Handler = typename SampleListener<Msg>::Handler;

  // A reader of a table topic (satyrr/topics/topic_table.hpp) with the row's reader profile.
  ReaderEndpoint(Participant& p, const topics::Topic& row, Handler handler)
      : ReaderEndpoint(p, row, row.reader_qos, std::move(handler)) {}
  // The same with another profile of deploy/dds/satyrr_profiles.xml.
  ReaderEndpoint(Participant& p, const topics::Topic& row, const std::string& reader_profile,
                 Handler handler)
      : listener_(std::make_unique<SampleListener<Msg>>(std::move(handler))) {
    reader_ = p.reader(p.topic<PubSubType>(row), reader_profile, listener_.get());
  }

  const SampleListener<Msg>& listener() const { return *listener_; }
  eprosima::fastdds::dds::DataReader* reader() const { return reader_; }

 private:
  std::unique_ptr<SampleListener<Msg>> listener_;
  eprosima::fastdds::dds::DataReader* reader_ = nullptr;
};

}  // namespace satyrr::dds
