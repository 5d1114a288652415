#include "satyrr/recorder/dds_recording.hpp"

#include <fastdds/dds/publisher/qos/DataWriterQos.hpp>
#include <fastdds/dds/subscriber/SampleInfo.hpp>
#include <sstream>
#include <stdexcept>

#include "satyrr/dds/sample_listener.hpp"
#include "satyrr/recorder/project_topics.hpp"
#include "satyrr/topics/topic.hpp"

namespace satyrr::recorder {

namespace fdds = eprosima::fastdds::dds;

namespace {

void duration_yaml(std::ostringstream& o, const char* key,
                   const eprosima::fastrtps::Duration_t& d) {
  o << "  " << key << ":\n    sec: " << d.seconds << "\n    nsec: " << d.nanosec << "\n";
}

// rosbag2's offered_qos_profiles: a YAML list of rmw QoS profiles (rmw enums: history 1
// keep_last / 2 keep_all; reliability 1 reliable / 2 best_effort; durability 1
// transient_local / 2 volatile; liveliness 1 automatic / 3 manual_by_topic).
std::string qos_yaml(const fdds::DataWriterQos& q) {
  std::ostringstream o;
  o << "- history: " << (q.history().kind == fdds::KEEP_ALL_HISTORY_QOS ? 2 : 1) << "\n"
    << "  depth: " << q.history().depth << "\n"
    << "  reliability: " << (q.reliability().kind == fdds::RELIABLE_RELIABILITY_QOS ? 1 : 2) << "\n"
    << "  durability: " << (q.durability().kind == fdds::VOLATILE_DURABILITY_QOS ? 2 : 1) << "\n";
  duration_yaml(o, "deadline", q.deadline().period);
  duration_yaml(o, "lifespan", q.lifespan().duration);
  o << "  liveliness: " << (q.liveliness().kind == fdds::AUTOMATIC_LIVELINESS_QOS ? 1 : 3) << "\n";
  duration_yaml(o, "liveliness_lease_duration", q.liveliness().lease_duration);
  o << "  avoid_ros_namespace_conventions: false\n";
  return o.str();
}

}  // namespace

std::vector<BagTopic> project_bag_topics(dds::Participant& p) {
  fdds::Publisher* pub = p.raw()->create_publisher(fdds::PUBLISHER_QOS_DEFAULT);
  if (pub == nullptr)
    throw std::runtime_error(
        "recorder: cannot create a publisher to read the writers' QoS profiles");
  std::vector<BagTopic> out;
  for (const auto& t : project_topics()) {
    fdds::DataWriterQos q;
    if (pub->get_datawriter_qos_from_profile(t.writer_profile, q) != ReturnCode_t::RETCODE_OK) {
      p.raw()->delete_publisher(pub);
      throw std::runtime_error("recorder: no data_writer profile '" + t.writer_profile +
                               "' in the DDS profiles");
    }
    out.push_back({topics::resolve(t.name, p.robot_name()), t.type, qos_yaml(q), t.idl_definition});
  }
  p.raw()->delete_publisher(pub);
  return out;
}

struct DdsRecording::Listener : fdds::DataReaderListener {
  Listener(Recorder& r, RecordRing& q, std::uint16_t t) : rec(r), ring(q), topic(t) {}

  // Fast DDS calls one reader's listener from its receive threads; the flag keeps the ring's
  // single producer single even if two of them ever overlap (uncontended: one atomic op).
  void on_data_available(fdds::DataReader* reader) override {
    while (busy.test_and_set(std::memory_order_acquire)) {
    }
    while (reader->take_next_sample(&sample, &info) == ReturnCode_t::RETCODE_OK) {
      if (!info.valid_data) continue;
      sample.topic = topic;
      sample.recv_stamp_ns = dds::to_ns(info.reception_timestamp);
      sample.source_stamp_ns = dds::to_ns(info.source_timestamp);
      rec.push(ring, sample);
    }
    busy.clear(std::memory_order_release);
  }
  void on_subscription_matched(fdds::DataReader*,
                               const fdds::SubscriptionMatchedStatus& s) override {
    matched.store(s.current_count, std::memory_order_relaxed);
  }

  Recorder& rec;
  RecordRing& ring;
  std::uint16_t topic;
  RecordSample sample{};
  fdds::SampleInfo info{};
  std::atomic_flag busy = ATOMIC_FLAG_INIT;
  std::atomic<int> matched{0};
};

DdsRecording::DdsRecording(dds::Participant& p, Recorder& rec) {
  const auto& topics = project_topics();
  for (std::size_t i = 0; i < topics.size(); ++i) {
    listeners_.push_back(
        std::make_unique<Listener>(rec, rec.add_producer(), static_cast<std::uint16_t>(i)));
  }
  std::vector<fdds::DataReader*> readers;
  try {
    for (std::size_t i = 0; i < topics.size(); ++i) {
      readers.push_back(
          p.reader(p.topic(topics::resolve(topics[i].name, p.robot_name()), topics[i].raw_type()),
                   topics[i].recorder_profile, listeners_[i].get()));
    }
  } catch (...) {
    // The listeners die with this half-made object: detach them from the readers made so far.
    for (auto* r : readers) r->set_listener(nullptr);
    throw;
  }
}

DdsRecording::~DdsRecording() = default;

std::vector<int> DdsRecording::matched_writers() const {
  std::vector<int> v;
  for (const auto& l : listeners_) v.push_back(l->matched.load(std::memory_order_relaxed));
  return v;
}

}  // namespace satyrr::recorder
