#include "satyrr/recorder/project_topics.hpp"

#include <satyrr_hello/HelloPubSubTypes.h>
#include <satyrr_msgs/ForceFeedbackPubSubTypes.h>
#include <satyrr_msgs/PassivityPortPubSubTypes.h>
#include <satyrr_msgs/HmiStatePubSubTypes.h>
#include <satyrr_msgs/LinkStatsPubSubTypes.h>
#include <satyrr_msgs/OperatorControlPubSubTypes.h>
#include <satyrr_msgs/RobotStatePubSubTypes.h>
#include <satyrr_msgs/TeleopCommandPubSubTypes.h>
#include <satyrr_msgs/wire.hpp>

#include <stdexcept>

#include "satyrr/recorder/idl_schema.hpp"
#include "satyrr/recorder/raw_pub_sub_type.hpp"

namespace satyrr::recorder {

namespace {

const std::string& idl_text(const std::string& stem) {
  for (const auto& [s, text] : embedded_idl_files()) {
    if (s == stem) return text;
  }
  throw std::logic_error("recorder: no embedded IDL " + stem + ".idl");
}

// rosbag2 "ros2idl": every part after a line of 80 '=' and "IDL: <resource name>".
std::string ros2idl(const std::string& type, const std::vector<std::string>& stems) {
  const std::string rule(80, '=');
  std::string out;
  for (std::size_t i = 0; i < stems.size(); ++i) {
    const std::string scope = type.substr(0, type.rfind('/') + 1);
    out += rule + "\nIDL: " + (i == 0 ? type : scope + stems[i]) + "\n" + idl_text(stems[i]);
    if (out.back() != '\n') out += '\n';
  }
  return out;
}

template <typename PubSubType>
ProjectTopic make(const std::string& name, const std::string& stem, const std::string& writer_profile,
                  const std::string& recorder_profile, bool versioned) {
  PubSubType generated;
  ProjectTopic t;
  t.name = name;
  t.type = resource_from_scoped(generated.getName());
  t.writer_profile = writer_profile;
  t.recorder_profile = recorder_profile;
  t.idl_definition = versioned ? ros2idl(t.type, {stem, "Common"}) : ros2idl(t.type, {stem});
  t.raw_type = [] { return eprosima::fastdds::dds::TypeSupport(new RawPubSubType<PubSubType>()); };
  t.max_serialized_bytes = generated.m_typeSize;
  // The embedded text must define the very type this build generated (same major, same name).
  IdlSchema check;
  check.add_ros2idl(t.idl_definition);
  if (check.find_struct(t.type) == nullptr) {
    throw std::logic_error("recorder: the embedded IDL does not define " + t.type);
  }
  if (t.max_serialized_bytes > kMaxSampleBytes) {
    throw std::logic_error("recorder: " + t.type + " may be " + std::to_string(t.max_serialized_bytes) +
                           " bytes, over a record slot (" + std::to_string(kMaxSampleBytes) + ")");
  }
  return t;
}

}  // namespace

const std::vector<ProjectTopic>& project_topics() {
  static const std::vector<ProjectTopic> topics = [] {
    namespace w = satyrr::wire;
    std::vector<ProjectTopic> v;
    v.push_back(make<w::TeleopCommandPubSubType>("satyrr/teleop_command", "TeleopCommand", "command_writer",
                                                 "recorder_best_effort_reader", true));
    v.push_back(make<w::RobotStatePubSubType>("satyrr/robot_state", "RobotState", "state_writer",
                                              "recorder_best_effort_reader", true));
    v.push_back(make<w::HmiStatePubSubType>("satyrr/hmi_state", "HmiState", "hmi_state_writer",
                                            "recorder_best_effort_reader", true));
    v.push_back(make<w::LinkStatsPubSubType>("satyrr/link_stats", "LinkStats", "link_stats_writer",
                                             "recorder_reliable_reader", true));
    v.push_back(make<w::ForceFeedbackPubSubType>("satyrr/force_feedback", "ForceFeedback", "force_feedback_writer",
                                                 "recorder_best_effort_reader", true));
    v.push_back(make<w::PassivityPortPubSubType>("satyrr/passivity_port_robot", "PassivityPort",
                                                 "passivity_port_writer", "recorder_best_effort_reader", true));
    v.push_back(make<w::PassivityPortPubSubType>("satyrr/passivity_port_hmi", "PassivityPort", "passivity_port_writer",
                                                 "recorder_best_effort_reader", true));
    v.push_back(make<w::OperatorControlPubSubType>("satyrr/operator_control", "OperatorControl",
                                                   "operator_control_writer", "recorder_durable_reader", true));
    v.push_back(make<satyrr::hello::ProtocolHelloPubSubType>("satyrr/hello", "Hello", "hello_writer",
                                                             "recorder_durable_reader", false));
    return v;
  }();
  return topics;
}

}  // namespace satyrr::recorder
