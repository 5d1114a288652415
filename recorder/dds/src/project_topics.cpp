#include "satyrr/recorder/project_topics.hpp"

#include <satyrr_hello/HelloPubSubTypes.h>
#include <satyrr_msgs/ForceFeedbackPubSubTypes.h>
#include <satyrr_msgs/HmiStatePubSubTypes.h>
#include <satyrr_msgs/LinkStatsPubSubTypes.h>
#include <satyrr_msgs/OperatorControlPubSubTypes.h>
#include <satyrr_msgs/PassivityPortPubSubTypes.h>
#include <satyrr_msgs/RobotStatePubSubTypes.h>
#include <satyrr_msgs/TeleopCommandPubSubTypes.h>

#include <algorithm>
#include <satyrr_msgs/wire.hpp>
#include <stdexcept>

#include "satyrr/recorder/idl_schema.hpp"
#include "satyrr/recorder/raw_pub_sub_type.hpp"
#include "satyrr/topics/topic_table.hpp"

namespace satyrr::recorder {

namespace {

const std::string& idl_text(const std::string& stem) {
  for (const auto& [s, text] : embedded_idl_files()) {
    if (s == stem) return text;
  }
  throw std::logic_error("recorder: no embedded IDL " + stem + ".idl");
}

// The stems `stem`'s IDL includes ("#include \"StreamHeader.idl\""), transitively, after it.
void with_includes(const std::string& stem, std::vector<std::string>& out) {
  if (std::find(out.begin(), out.end(), stem) != out.end()) return;
  out.push_back(stem);
  const std::string& text = idl_text(stem);
  const std::string marker = "#include \"";
  for (std::size_t at = text.find(marker); at != std::string::npos;
       at = text.find(marker, at + 1)) {
    const std::size_t begin = at + marker.size();
    const std::size_t end = text.find(".idl\"", begin);
    if (end == std::string::npos) continue;
    with_includes(text.substr(begin, end - begin), out);
  }
}

// rosbag2 "ros2idl": every part after a line of 80 '=' and "IDL: <resource name>": the type's
// own file first, then every file it includes.
std::string ros2idl(const std::string& type, const std::string& root_stem) {
  std::vector<std::string> stems;
  with_includes(root_stem, stems);
  const std::string rule(80, '=');
  const std::string scope = type.substr(0, type.rfind('/') + 1);
  std::string out;
  for (std::size_t i = 0; i < stems.size(); ++i) {
    out += rule + "\nIDL: " + (i == 0 ? type : scope + stems[i] + "_") + "\n" + idl_text(stems[i]);
    if (out.back() != '\n') out += '\n';
  }
  return out;
}

template <typename PubSubType>
ProjectTopic make(const topics::Topic& row) {
  PubSubType generated;
  if (!row.has_type(generated.getName())) {
    throw std::logic_error(std::string("recorder: topic ") + row.name + " is of type " + row.type +
                           " in the topic table, the code records " + generated.getName());
  }
  ProjectTopic t;
  t.name = row.name;
  t.type = resource_from_scoped(generated.getName());
  t.writer_profile = row.writer_qos;
  t.recorder_profile = row.recorder_qos;
  // The wire types' files are named after their message (and include their dependencies);
  // the hello's is Hello.idl.
  t.idl_definition =
      row.module == topics::Module::kWire ? ros2idl(t.type, row.type) : ros2idl(t.type, "Hello");
  t.raw_type = [] { return eprosima::fastdds::dds::TypeSupport(new RawPubSubType<PubSubType>()); };
  t.max_serialized_bytes = generated.m_typeSize;
  // The embedded text must define the very type this build generated (same major, same name).
  IdlSchema check;
  check.add_ros2idl(t.idl_definition);
  if (check.find_struct(t.type) == nullptr) {
    throw std::logic_error("recorder: the embedded IDL does not define " + t.type);
  }
  if (t.max_serialized_bytes > kMaxSampleBytes) {
    throw std::logic_error("recorder: " + t.type + " may be " +
                           std::to_string(t.max_serialized_bytes) + " bytes, over a record slot (" +
                           std::to_string(kMaxSampleBytes) + ")");
  }
  return t;
}

}  // namespace

const std::vector<ProjectTopic>& project_topics() {
  static const std::vector<ProjectTopic> topics = [] {
    namespace w = satyrr::wire;
    std::vector<ProjectTopic> v;
    v.push_back(make<w::TeleopCommandPubSubType>(topics::kTeleopCommand));
    v.push_back(make<w::RobotStatePubSubType>(topics::kRobotState));
    v.push_back(make<w::HmiStatePubSubType>(topics::kHmiState));
    v.push_back(make<w::LinkStatsPubSubType>(topics::kLinkStats));
    v.push_back(make<w::ForceFeedbackPubSubType>(topics::kForceFeedback));
    v.push_back(make<w::PassivityPortPubSubType>(topics::kPassivityPortRobot));
    v.push_back(make<w::PassivityPortPubSubType>(topics::kPassivityPortHmi));
    v.push_back(make<w::OperatorControlPubSubType>(topics::kOperatorControl));
    v.push_back(make<satyrr::hello::ProtocolHelloPubSubType>(topics::kHello));
    // Every topic of the table, each once (the recorder records the whole project).
    if (v.size() != topics::kAll.size())
      throw std::logic_error("recorder: not every topic of the table is recorded");
    return v;
  }();
  return topics;
}

}  // namespace satyrr::recorder
