#pragma once
// One Fast DDS participant with its publisher and subscriber, built from an XML profile.
// Setup only: everything here may throw std::runtime_error with a message naming the
// profile and what failed. Fast DDS 2.9.1 threads inherit the creating thread's scheduling:
// the agents create it on their DDS set-up thread (satyrr/agent/dds_setup_thread.hpp).
#include <fastdds/dds/domain/DomainParticipant.hpp>
#include <fastdds/dds/publisher/DataWriter.hpp>
#include <fastdds/dds/publisher/Publisher.hpp>
#include <fastdds/dds/subscriber/DataReader.hpp>
#include <fastdds/dds/subscriber/DataReaderListener.hpp>
#include <fastdds/dds/subscriber/Subscriber.hpp>
#include <fastdds/dds/topic/Topic.hpp>
#include <fastdds/dds/topic/TypeSupport.hpp>
#include <string>
#include <vector>

#include "satyrr/dds/dds_config.hpp"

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
  eprosima::fastdds::dds::Topic* topic(const std::string& name, eprosima::fastdds::dds::TypeSupport type);
  // The topic of a generated type, e.g. topic<satyrr::msg::RobotStatePubSubType>("satyrr/robot_state").
  template <typename PubSubType>
  eprosima::fastdds::dds::Topic* topic(const std::string& name) {
    return topic(name, eprosima::fastdds::dds::TypeSupport(new PubSubType()));
  }
  // Endpoint QoS from the XML profile named `profile` (e.g. "command_writer").
  eprosima::fastdds::dds::DataWriter* writer(eprosima::fastdds::dds::Topic* t, const std::string& profile);
  eprosima::fastdds::dds::DataReader* reader(eprosima::fastdds::dds::Topic* t, const std::string& profile,
                                             eprosima::fastdds::dds::DataReaderListener* listener);
  eprosima::fastdds::dds::DomainParticipant* raw() const { return participant_; }

 private:
  eprosima::fastdds::dds::DomainParticipant* participant_ = nullptr;
  eprosima::fastdds::dds::Publisher* publisher_ = nullptr;
  eprosima::fastdds::dds::Subscriber* subscriber_ = nullptr;
  std::string profiles_file_;
};

}  // namespace satyrr::dds
