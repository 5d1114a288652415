#include "satyrr/agent/hello_exchange.hpp"

#include <fastdds/dds/subscriber/SampleInfo.hpp>
#include <satyrr_msgs/wire.hpp>
#include <stdexcept>

#include "satyrr/common/clock.hpp"
#include "satyrr/dds/sample_listener.hpp"
#include "satyrr/topics/topic_table.hpp"

namespace satyrr::agent {
namespace fdds = eprosima::fastdds::dds;

const char* software_version() noexcept { return SATYRR_SOFTWARE_VERSION; }

class HelloExchange::Listener : public fdds::DataReaderListener {
 public:
  explicit Listener(HelloExchange& owner) : owner_(owner) {}
  void on_data_available(fdds::DataReader* reader) override {
    while (reader->take_next_sample(&msg_, &info_) == ReturnCode_t::RETCODE_OK) {
      if (!info_.valid_data) continue;
      // Recorded as taken (this agent's own hello comes back to it: recorded once, as written).
      if (owner_.sink_ != nullptr &&
          eprosima::fastrtps::rtps::iHandle2GUID(info_.publication_handle).guidPrefix !=
              owner_.own_prefix_) {
        owner_.sink_->record(msg_, dds::to_ns(info_.reception_timestamp),
                             dds::to_ns(info_.source_timestamp));
      }
      owner_.on_hello(msg_, info_.publication_handle);
    }
  }
  // A hello writer unmatched: its agent stopped (or was lost to the liveliness timeout).
  void on_subscription_matched(fdds::DataReader*,
                               const fdds::SubscriptionMatchedStatus& status) override {
    if (status.current_count_change < 0) owner_.on_writer_gone(status.last_publication_handle);
  }

 private:
  HelloExchange& owner_;
  satyrr::hello::ProtocolHello msg_;
  fdds::SampleInfo info_;
};

HelloExchange::HelloExchange(dds::Participant& p, std::string_view role,
                             std::string_view watch_role, std::uint64_t session_id,
                             std::int64_t start_realtime_ns,
                             SampleSink<satyrr::hello::ProtocolHello>* sink)
    : watch_role_(watch_role),
      table_(kWireMajor, session_id),
      own_prefix_(p.raw()->guid().guidPrefix),
      sink_(sink),
      listener_(std::make_unique<Listener>(*this)) {
  satyrr::hello::ProtocolHello own;
  own.session_id(session_id);
  own.role(std::string(role));
  own.protocol_major(kWireMajor);
  own.protocol_minor(kWireMinor);
  own.software_version(software_version());
  own.start_stamp_realtime_ns(start_realtime_ns);
  // This agent's hello goes into the recording (the tap's producer is this thread until the
  // reader exists, the listener's after: the reader's creation orders the two).
  const std::int64_t written_ns = realtime_now_ns();
  if (sink_ != nullptr) sink_->record(own, written_ns, written_ns);
  const topics::Topic& row = topics::kHello;
  auto* topic = p.topic<satyrr::hello::ProtocolHelloPubSubType>(row);
  reader_ = p.reader(topic, row.reader_qos, listener_.get());
  writer_ = p.writer(topic, row.writer_qos);
  if (!writer_->write(&own))
    throw std::runtime_error(std::string("could not publish this agent's hello on ") + row.name);
}

// The participant (owned by the caller) goes first and takes the reader with it; the
// listener is only destroyed here, after that.
HelloExchange::~HelloExchange() = default;

void HelloExchange::on_hello(const satyrr::hello::ProtocolHello& m,
                             const eprosima::fastrtps::rtps::InstanceHandle_t& writer) {
  peers::PeerHello hello;
  hello.session_id = m.session_id();
  hello.role = m.role().to_string();
  hello.protocol_major = m.protocol_major();
  hello.protocol_minor = m.protocol_minor();
  hello.software_version = m.software_version().to_string();
  std::lock_guard<std::mutex> lock(mutex_);
  hellos_.fetch_add(1, std::memory_order_relaxed);
  table_.on_hello(hello);
  bool known = false;
  for (auto& [handle, session] : writers_) {
    if (handle == writer) {
      session = hello.session_id;
      known = true;
    }
  }
  if (!known && writers_.size() < peers::PeerTable::kMaxPeers)
    writers_.emplace_back(writer, hello.session_id);
  only_incompatible_.store(table_.only_incompatible(watch_role_), std::memory_order_relaxed);
}

void HelloExchange::on_writer_gone(const eprosima::fastrtps::rtps::InstanceHandle_t& writer) {
  std::lock_guard<std::mutex> lock(mutex_);
  for (const auto& [handle, session] : writers_) {
    if (handle == writer) table_.on_gone(session);
  }
  only_incompatible_.store(table_.only_incompatible(watch_role_), std::memory_order_relaxed);
}

peers::PeerTable HelloExchange::peers() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return table_;
}

}  // namespace satyrr::agent
