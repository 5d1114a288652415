#pragma once
// DataReader listener that takes every sample at arrival, on the DDS listener thread, and
// hands it to a handler as one Received<Msg>: the sample, the writer that wrote it and its
// reception stamps (typically: writer binding and a link monitor, then a LatestSlot for the
// loop). The message buffer is a member, so taking allocates nothing for
// bounded types. Deadline-missed and liveliness-lost events are counted for the link monitor.
#include <time.h>

#include <atomic>
#include <cstdint>
#include <cstring>
#include <fastdds/dds/core/status/DeadlineMissedStatus.hpp>
#include <fastdds/dds/core/status/LivelinessChangedStatus.hpp>
#include <fastdds/dds/subscriber/DataReader.hpp>
#include <fastdds/dds/subscriber/DataReaderListener.hpp>
#include <fastdds/dds/subscriber/SampleInfo.hpp>
#include <functional>

#include "satyrr/common/writer_id.hpp"

namespace satyrr::dds {

inline std::int64_t to_ns(const eprosima::fastrtps::rtps::Time_t& t) {
  return static_cast<std::int64_t>(t.seconds()) * 1'000'000'000LL +
         static_cast<std::int64_t>(t.nanosec());
}

inline WriterId to_writer_id(const eprosima::fastrtps::rtps::GUID_t& g) {
  WriterId id;
  std::memcpy(id.guid.data(), g.guidPrefix.value, 12);
  std::memcpy(id.guid.data() + 12, g.entityId.value, 4);
  return id;
}

// What the DDS edge hands over for each sample that arrives.
template <typename Msg>
struct Received {
  const Msg& sample;
  WriterId writer;                      // DataWriter GUID (SampleInfo publication handle)
  std::int64_t rx_realtime_ns = 0;      // DDS reception stamp (this host's realtime clock)
  std::int64_t rx_mono_ns = 0;          // this host's monotonic clock when the listener took it
  std::int64_t source_realtime_ns = 0;  // DDS source stamp (the writer's realtime clock)
};

template <typename Msg>
class SampleListener : public eprosima::fastdds::dds::DataReaderListener {
 public:
  using Handler = std::function<void(const Received<Msg>&)>;
  explicit SampleListener(Handler handler) : handler_(std::move(handler)) {}

  void on_data_available(eprosima::fastdds::dds::DataReader* reader) override {
    while (reader->take_next_sample(&msg_, &info_) == ReturnCode_t::RETCODE_OK) {
      if (!info_.valid_data) continue;
      timespec mono{};
      clock_gettime(CLOCK_MONOTONIC, &mono);
      const Received<Msg> r{
          msg_, to_writer_id(eprosima::fastrtps::rtps::iHandle2GUID(info_.publication_handle)),
          to_ns(info_.reception_timestamp),
          static_cast<std::int64_t>(mono.tv_sec) * 1'000'000'000LL + mono.tv_nsec,
          to_ns(info_.source_timestamp)};
      handler_(r);
    }
  }
  void on_requested_deadline_missed(
      eprosima::fastdds::dds::DataReader*,
      const eprosima::fastdds::dds::RequestedDeadlineMissedStatus&) override {
    deadline_missed_.fetch_add(1, std::memory_order_relaxed);
  }
  void on_liveliness_changed(
      eprosima::fastdds::dds::DataReader*,
      const eprosima::fastdds::dds::LivelinessChangedStatus& status) override {
    if (status.not_alive_count_change > 0) {
      liveliness_lost_.fetch_add(static_cast<std::uint32_t>(status.not_alive_count_change),
                                 std::memory_order_relaxed);
    }
    alive_writers_.store(status.alive_count, std::memory_order_relaxed);
  }
  void on_subscription_matched(
      eprosima::fastdds::dds::DataReader*,
      const eprosima::fastdds::dds::SubscriptionMatchedStatus& status) override {
    matched_writers_.store(status.current_count, std::memory_order_relaxed);
  }

  std::uint32_t deadline_missed() const { return deadline_missed_.load(std::memory_order_relaxed); }
  std::uint32_t liveliness_lost() const { return liveliness_lost_.load(std::memory_order_relaxed); }
  std::int32_t matched_writers() const { return matched_writers_.load(std::memory_order_relaxed); }
  std::int32_t alive_writers() const { return alive_writers_.load(std::memory_order_relaxed); }

 private:
  Handler handler_;
  Msg msg_{};
  eprosima::fastdds::dds::SampleInfo info_{};
  std::atomic<std::uint32_t> deadline_missed_{0};
  std::atomic<std::uint32_t> liveliness_lost_{0};
  std::atomic<std::int32_t> matched_writers_{0};
  std::atomic<std::int32_t> alive_writers_{0};
};

}  // namespace satyrr::dds
