#include "satyrr/dds/participant.hpp"

#include <fastdds/rtps/transport/UDPv4TransportDescriptor.h>
#include <fastdds/rtps/transport/test_UDPv4TransportDescriptor.h>
#include <fastrtps/utils/IPLocator.h>

#include <algorithm>
#include <cmath>
#include <fastdds/dds/domain/DomainParticipantFactory.hpp>
#include <fastdds/dds/domain/qos/DomainParticipantQos.hpp>
#include <memory>
#include <mutex>
#include <stdexcept>

#include "satyrr/dds/certificate_validity.hpp"

namespace satyrr::dds {
namespace fdds = eprosima::fastdds::dds;
using eprosima::fastrtps::rtps::IPLocator;
using eprosima::fastrtps::rtps::Locator_t;

namespace {

// RTPS well-known ports (PB 7400, DG 250, d1 10, PG 2): metatraffic unicast port of a
// participant, so unicast initial peers need no multicast to find each other.
std::uint32_t metatraffic_unicast_port(int domain_id, int participant_id) {
  return static_cast<std::uint32_t>(7400 + 250 * domain_id + 10 + 2 * participant_id);
}

Locator_t udpv4_locator(const std::string& address, std::uint32_t port) {
  Locator_t loc;
  loc.kind = LOCATOR_KIND_UDPv4;
  IPLocator::setIPv4(loc, address);
  loc.port = port;
  return loc;
}

void load_profiles_once(const std::string& file) {
  static std::mutex mutex;
  static std::vector<std::string> loaded;
  std::lock_guard<std::mutex> lock(mutex);
  for (const auto& f : loaded) {
    if (f == file) return;
  }
  if (fdds::DomainParticipantFactory::get_instance()->load_XML_profiles_file(file) !=
      ReturnCode_t::RETCODE_OK) {
    throw std::runtime_error("Fast DDS could not load the XML profiles file " + file);
  }
  loaded.push_back(file);
}

void apply_overrides(const DdsConfig& cfg, int participant_id, fdds::DomainParticipantQos& qos) {
  auto& builtin = qos.wire_protocol().builtin;
  qos.wire_protocol().participant_id = participant_id;
  // Peers from the YAML override, else the profile's addresses; either way their ports are
  // recomputed for this domain id.
  std::vector<std::string> peers = cfg.initial_peers;
  if (peers.empty()) {
    for (const auto& loc : builtin.initialPeersList) {
      const std::string addr = IPLocator::ip_to_string(loc);
      if (std::find(peers.begin(), peers.end(), addr) == peers.end()) peers.push_back(addr);
    }
  }
  if (!peers.empty()) {
    builtin.initialPeersList.clear();
    for (const auto& peer : peers) {
      // The peer's robot (0) and HMI (1) participants, and two spares.
      for (int pid = 0; pid < 4; ++pid) {
        builtin.initialPeersList.push_back(
            udpv4_locator(peer, metatraffic_unicast_port(cfg.domain_id, pid)));
      }
    }
  }
  // A profile that lists metatraffic unicast locators disables multicast discovery; give
  // them this participant's well-known port and, when configured, the chosen interface.
  if (!builtin.metatrafficUnicastLocatorList.empty()) {
    eprosima::fastrtps::rtps::LocatorList_t fixed;
    for (auto loc : builtin.metatrafficUnicastLocatorList) {
      if (!cfg.interface_address.empty()) IPLocator::setIPv4(loc, cfg.interface_address);
      loc.port = metatraffic_unicast_port(cfg.domain_id, participant_id);
      fixed.push_back(loc);
    }
    builtin.metatrafficUnicastLocatorList = fixed;
  }
  if (!cfg.interface_address.empty()) {
    for (auto& t : qos.transport().user_transports) {
      if (auto udp =
              std::dynamic_pointer_cast<eprosima::fastdds::rtps::UDPv4TransportDescriptor>(t)) {
        udp->interfaceWhiteList = {cfg.interface_address};
      }
    }
  }
  if (cfg.test_drop_data_percent > 0.0) {
    auto t = std::make_shared<eprosima::fastdds::rtps::test_UDPv4TransportDescriptor>();
    t->dropDataMessagesPercentage =
        static_cast<std::uint8_t>(std::lround(cfg.test_drop_data_percent));
    qos.transport().user_transports = {t};
    qos.transport().use_builtin_transports = false;
  }
}

}  // namespace

Participant::Participant(const DdsConfig& cfg, const std::string& name, int participant_id)
    : profiles_file_(cfg.profiles_file), robot_name_(cfg.robot_name) {
  if (!topics::valid_robot_name(robot_name_)) {
    throw std::runtime_error("DDS participant " + name + ": robot name '" + robot_name_ +
                             "' is not a ROS 2 name token ([a-z][a-z0-9_]*, no '__', no "
                             "trailing '_')");
  }
  auto* factory = fdds::DomainParticipantFactory::get_instance();
  load_profiles_once(cfg.profiles_file);
  fdds::DomainParticipantQos qos;
  if (factory->get_participant_qos_from_profile(cfg.participant_profile, qos) !=
      ReturnCode_t::RETCODE_OK) {
    throw std::runtime_error("no participant profile '" + cfg.participant_profile + "' in " +
                             cfg.profiles_file);
  }
  qos.name(name);
  apply_overrides(cfg, participant_id, qos);
  secure_ = cfg.security.enabled;
  if (secure_) {
    // A clock not yet set at boot makes every certificate "not yet valid": say so and wait
    // rather than let Fast DDS fail without naming the cause.
    wait_for_valid_certificates(cfg.security, name.c_str());
    for (const auto& [key, value] : security_properties(cfg.security)) {
      qos.properties().properties().emplace_back(key, value);
    }
  }
  participant_ = factory->create_participant(static_cast<fdds::DomainId_t>(cfg.domain_id), qos,
                                             &auth_, fdds::StatusMask::none());
  if (participant_ == nullptr) {
    std::string why = "could not create the DDS participant '" + name + "' on domain " +
                      std::to_string(cfg.domain_id) + " from profile '" + cfg.participant_profile +
                      "'";
    if (secure_) {
      why +=
          " with DDS Security: Fast DDS refused the security files (its error above names the "
          "step: "
          "certificate, private key, CRL, governance or permissions signature, subject name); "
          "files: " +
          cfg.security.identity_certificate + ", " + cfg.security.permissions;
    }
    throw std::runtime_error(why);
  }
  publisher_ = participant_->create_publisher(fdds::PUBLISHER_QOS_DEFAULT);
  subscriber_ = participant_->create_subscriber(fdds::SUBSCRIBER_QOS_DEFAULT);
  if (publisher_ == nullptr || subscriber_ == nullptr) {
    throw std::runtime_error("could not create the DDS publisher/subscriber");
  }
}

void Participant::AuthListener::onParticipantAuthentication(
    fdds::DomainParticipant*, eprosima::fastrtps::rtps::ParticipantAuthenticationInfo&& info) {
  using Status = eprosima::fastrtps::rtps::ParticipantAuthenticationInfo;
  if (info.status == Status::AUTHORIZED_PARTICIPANT) {
    accepted.fetch_add(1, std::memory_order_relaxed);
  } else {
    rejected.fetch_add(1, std::memory_order_relaxed);
  }
}

Participant::~Participant() {
  if (participant_ != nullptr) {
    participant_->delete_contained_entities();
    fdds::DomainParticipantFactory::get_instance()->delete_participant(participant_);
  }
}

std::size_t Participant::writer_count() const {
  std::vector<fdds::DataWriter*> writers;
  if (publisher_ != nullptr) publisher_->get_datawriters(writers);
  return writers.size();
}

std::size_t Participant::reader_count() const {
  std::vector<fdds::DataReader*> readers;
  if (subscriber_ != nullptr) subscriber_->get_datareaders(readers);
  return readers.size();
}

fdds::Topic* Participant::find_topic(const std::string& name) const {
  return dynamic_cast<fdds::Topic*>(participant_->lookup_topicdescription(name));
}

std::atomic<std::uint64_t>& Participant::failures_of(const std::string& topic_name) {
  auto& c = failures_[topic_name];
  if (!c) c = std::make_unique<std::atomic<std::uint64_t>>(0);
  return *c;
}

std::vector<std::pair<std::string, std::uint64_t>> Participant::deserialise_failures() const {
  std::vector<std::pair<std::string, std::uint64_t>> out;
  for (const auto& [name, counter] : failures_) {
    if (std::find(read_topics_.begin(), read_topics_.end(), name) == read_topics_.end()) continue;
    out.emplace_back(name, counter->load(std::memory_order_relaxed));
  }
  return out;
}

void Participant::check_type(const topics::Topic& row, const std::string& generated_type) {
  if (!row.has_type(generated_type)) {
    throw std::logic_error(std::string("topic ") + row.name +
                           ": the topic table (idl/topics.tsv) names type " + row.type +
                           ", the code uses " + generated_type);
  }
}

fdds::Topic* Participant::topic(const std::string& name, fdds::TypeSupport type) {
  // One topic per name: a topic both read and written is created once.
  if (auto* existing = find_topic(name)) {
    if (existing->get_type_name() != type.get_type_name()) {
      throw std::runtime_error("DDS topic " + name + " exists with type " +
                               existing->get_type_name());
    }
    return existing;
  }
  if (type.register_type(participant_) != ReturnCode_t::RETCODE_OK) {
    throw std::runtime_error("could not register the DDS type of topic " + name);
  }
  auto* t = participant_->create_topic(name, type.get_type_name(), fdds::TOPIC_QOS_DEFAULT);
  if (t == nullptr) throw std::runtime_error("could not create the DDS topic " + name);
  return t;
}

fdds::DataWriter* Participant::writer(fdds::Topic* t, const std::string& profile) {
  auto* w = publisher_->create_datawriter_with_profile(t, profile);
  if (w == nullptr) {
    // Named by topic: with DDS Security the usual cause is a permissions file that does not
    // grant it (another robot's topics, a role that may not write it).
    throw std::runtime_error("could not create a DataWriter of topic " + t->get_name() +
                             " with profile '" + profile + "' from " + profiles_file_ +
                             (secure_ ? " (does this identity's permissions grant it?)" : ""));
  }
  return w;
}

fdds::DataReader* Participant::reader(fdds::Topic* t, const std::string& profile,
                                      fdds::DataReaderListener* listener) {
  auto* r =
      subscriber_->create_datareader_with_profile(t, profile, listener, fdds::StatusMask::all());
  if (r == nullptr) {
    throw std::runtime_error("could not create a DataReader of topic " + t->get_name() +
                             " with profile '" + profile + "' from " + profiles_file_ +
                             (secure_ ? " (does this identity's permissions grant it?)" : ""));
  }
  const std::string name = t->get_name();
  if (std::find(read_topics_.begin(), read_topics_.end(), name) == read_topics_.end())
    read_topics_.push_back(name);
  return r;
}

}  // namespace satyrr::dds
