#pragma once
// metadata.yaml beside a bag's files, rosbag2's format version 8 (rosbag2_bagfile_information:
// storage_identifier sqlite3, duration, starting_time, message_count,
// topics_with_message_count, relative_file_paths, files, custom_data, ros_distro).
// Written by hand (no YAML library in the recorder), mode 0600, replaced atomically
// (write + rename). Pure formatting + one file write.
#include <cstdint>
#include <string>
#include <vector>

namespace satyrr::recorder {

inline constexpr int kRosbag2MetadataVersion = 8;
inline constexpr int kRosbag2SqliteSchemaVersion = 4;
inline constexpr const char* kRosDistro = "jazzy";  // the rosbag2 release whose layout this follows

struct BagTopic {
  std::string name;  // DDS topic (a name of the topic table, idl/topics.tsv)
  std::string type;  // rosbag2 resource form, e.g. "satyrr_v2_msgs/msg/dds_/TeleopCommand_"
  std::string offered_qos_yaml;  // rosbag2's QoS profile list (YAML text)
  std::string idl_definition;    // complete ros2idl definition (message_definitions)
};

struct BagFileInfo {
  std::string relative_path;
  std::int64_t start_ns = 0;
  std::int64_t end_ns = 0;
  std::uint64_t message_count = 0;
};

struct BagMetadata {
  std::vector<BagTopic> topics;
  std::vector<std::uint64_t> topic_counts;
  std::vector<BagFileInfo> files;
  std::int64_t start_ns = 0;
  std::int64_t end_ns = 0;
  std::uint64_t message_count = 0;
  std::vector<std::pair<std::string, std::string>> custom_data;  // e.g. recorder drops
};

std::string format_metadata_yaml(const BagMetadata& m);
// Writes dir/metadata.yaml (0600, via a temporary file and rename); false and `error` on failure.
bool write_metadata_yaml(const std::string& dir, const BagMetadata& m, std::string& error);

}  // namespace satyrr::recorder
