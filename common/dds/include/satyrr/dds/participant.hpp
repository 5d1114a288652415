#pragma once
// One Fast DDS participant with its publisher and subscriber, built from an XML profile.
// Setup only: everything here may throw std::runtime_error with a message naming the
// profile and what failed. Fast DDS 2.9.1 threads inherit the creating thread's scheduling:
// the agents create it on their DDS set-up thread (satyrr/agent/dds_setup_thread.hpp).
#include <atomic>
#include <cstdint>
#include <fastdds/dds/domain/DomainParticipant.hpp>
#include <fastdds/dds/domain/DomainParticipantListener.hpp>
#include <fastdds/dds/publisher/DataWriter.hpp>
#include <fastdds/dds/publisher/Publisher.hpp>
#include <fastdds/dds/subscriber/DataReader.hpp>
#include <fastdds/dds/subscriber/DataReaderListener.hpp>
#include <fastdds/dds/subscriber/Subscriber.hpp>
#include <fastdds/dds/topic/Topic.hpp>
#include <fastdds/dds/topic/TypeSupport.hpp>
#include <map>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "satyrr/dds/counting_pub_sub_type.hpp"
#include "satyrr/dds/dds_config.hpp"
#include "satyrr/topics/topic.hpp"

namespace satyrr::dds {

class Participant {
 public:
  // `participant_id` fixes the participant's well-known ports (robot 0, HMI 1), so unicast
  // peers can be listed without multicast discovery.
  Participant(const DdsConfig& cfg, const std::string& name, int participant_id);
  ~Participant();
  Participant(const Participant&) = delete;
  Participant& operator=(const Participant&) = delete;

  // The topic `name` (created on first use; the same Topic for every later call).
  eprosima::fastdds::dds::Topic* topic(const std::string& name,
                                       eprosima::fastdds::dds::TypeSupport type);
  // The topic of a generated type, e.g. topic<satyrr::wire::RobotStatePubSubType>(name),
  // its samples decoded by a CountingPubSubType that counts the undecodable ones for this
  // topic (deserialise_failures). One type per topic: the type registered first decodes
  // (a later call for the same topic returns the existing Topic, its type name checked).
  template <typename PubSubType>
  eprosima::fastdds::dds::Topic* topic(const std::string& name) {
    return topic(name, eprosima::fastdds::dds::TypeSupport(
                           new CountingPubSubType<PubSubType>(&failures_of(name))));
  }
  // The topic of a row of the topic table (satyrr/topics/topic_table.hpp), e.g.
  // topic<satyrr::wire::RobotStatePubSubType>(topics::kRobotState); throws std::logic_error
  // when the generated type is not the row's.
  template <typename PubSubType>
  eprosima::fastdds::dds::Topic* topic(const topics::Topic& row) {
    check_type(row, PubSubType().getName());
    return topic<PubSubType>(name_of(row));
  }
  // A DataWriter of a table topic, with the row's writer profile.
  template <typename PubSubType>
  eprosima::fastdds::dds::DataWriter* writer(const topics::Topic& row) {
    return writer(topic<PubSubType>(row), row.writer_qos);
  }
  // Endpoint QoS from the XML profile named `profile` (e.g. "command_writer").
  eprosima::fastdds::dds::DataWriter* writer(eprosima::fastdds::dds::Topic* t,
                                             const std::string& profile);
  eprosima::fastdds::dds::DataReader* reader(eprosima::fastdds::dds::Topic* t,
                                             const std::string& profile,
                                             eprosima::fastdds::dds::DataReaderListener* listener);
  eprosima::fastdds::dds::DomainParticipant* raw() const { return participant_; }
  // The robot whose topics this participant uses (DdsConfig::robot_name) and a table row's
  // DDS topic name for it (rt/alpha/robot_state).
  const std::string& robot_name() const { return robot_name_; }
  std::string name_of(const topics::Topic& row) const { return topics::dds_name(row, robot_name_); }
  // DataWriters and DataReaders created so far (a read-only participant has no writer).
  std::size_t writer_count() const;
  std::size_t reader_count() const;

  // With DDS Security: remote participants that failed authentication (another CA, a
  // revoked or expired certificate, a bad handshake) and that passed it, as this side saw
  // it: Fast DDS reports a failed handshake on the side that verified the peer first, the
  // other side's handshake just times out (not counted). Any thread.
  std::uint64_t unauthenticated_participants() const {
    return auth_.rejected.load(std::memory_order_relaxed);
  }
  std::uint64_t authenticated_participants() const {
    return auth_.accepted.load(std::memory_order_relaxed);
  }
  bool secure() const { return secure_; }

  // Samples of each topic this participant reads that could not be decoded (topic name,
  // count), in topic-name order. Any thread.
  std::vector<std::pair<std::string, std::uint64_t>> deserialise_failures() const;

 private:
  static void check_type(const topics::Topic& row, const std::string& generated_type);
  eprosima::fastdds::dds::Topic* find_topic(const std::string& name) const;
  std::atomic<std::uint64_t>& failures_of(const std::string& topic_name);

  struct AuthListener : eprosima::fastdds::dds::DomainParticipantListener {
    void onParticipantAuthentication(
        eprosima::fastdds::dds::DomainParticipant*,
        eprosima::fastrtps::rtps::ParticipantAuthenticationInfo&& info) override;
    std::atomic<std::uint64_t> rejected{0};
    std::atomic<std::uint64_t> accepted{0};
  };

  // Setup adds entries (topic()); afterwards only the counters change.
  std::map<std::string, std::unique_ptr<std::atomic<std::uint64_t>>> failures_;
  std::vector<std::string> read_topics_;
  eprosima::fastdds::dds::DomainParticipant* participant_ = nullptr;
  eprosima::fastdds::dds::Publisher* publisher_ = nullptr;
  eprosima::fastdds::dds::Subscriber* subscriber_ = nullptr;
  std::string profiles_file_;
  std::string robot_name_;
  AuthListener auth_;
  bool secure_ = false;
};

}  // namespace satyrr::dds
