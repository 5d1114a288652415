#pragma once
// Every topic of idl/ (the versioned types of this build's wire major and the hello topic),
// with its type's complete IDL (embedded at build time from the IDL the types were generated
// from) and the project's QoS profiles: the writers' (the offered QoS stored in the bag) and
// the recorder's readers' (deploy/dds/satyrr_profiles.xml, recorder_*_reader: deep history,
// reliable where the writers are, so recording loses nothing the link delivers).
#include <fastdds/dds/topic/TypeSupport.hpp>
#include <functional>
#include <string>
#include <vector>

namespace satyrr::recorder {

struct ProjectTopic {
  std::string name;  // the DDS topic's pattern (topic table, idl/topics.tsv): "rt/{robot}/..."
  std::string type;  // rosbag2 resource form: "satyrr_v2_msgs/msg/dds_/TeleopCommand_"
  std::string writer_profile;    // "command_writer"
  std::string recorder_profile;  // "recorder_best_effort_reader"
  std::string idl_definition;    // complete ros2idl definition
  std::function<eprosima::fastdds::dds::TypeSupport()>
      raw_type;                          // a RawPubSubType of the generated type
  std::size_t max_serialized_bytes = 0;  // the generated type's bound (header included)
};

const std::vector<ProjectTopic>& project_topics();
// The IDL files as embedded (stem -> text), e.g. "TeleopCommand".
const std::vector<std::pair<std::string, std::string>>& embedded_idl_files();

}  // namespace satyrr::recorder
