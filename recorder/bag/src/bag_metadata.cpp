#include "satyrr/recorder/bag_metadata.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <sstream>

namespace satyrr::recorder {

namespace {

std::string quoted(const std::string& s) {
  std::string q = "\"";
  for (const char c : s) {
    if (c == '"' || c == '\\') q += '\\';
    if (c == '\n') {
      q += "\\n";
      continue;
    }
    q += c;
  }
  return q + "\"";
}

}  // namespace

std::string format_metadata_yaml(const BagMetadata& m) {
  std::ostringstream o;
  const std::int64_t duration = m.end_ns > m.start_ns ? m.end_ns - m.start_ns : 0;
  o << "rosbag2_bagfile_information:\n"
    << "  version: " << kRosbag2MetadataVersion << "\n"
    << "  storage_identifier: sqlite3\n"
    << "  duration:\n    nanoseconds: " << duration << "\n"
    << "  starting_time:\n    nanoseconds_since_epoch: " << m.start_ns << "\n"
    << "  message_count: " << m.message_count << "\n"
    << "  topics_with_message_count:\n";
  for (std::size_t i = 0; i < m.topics.size(); ++i) {
    const auto& t = m.topics[i];
    o << "    - topic_metadata:\n"
      << "        name: " << quoted(t.name) << "\n"
      << "        type: " << quoted(t.type) << "\n"
      << "        serialization_format: cdr\n"
      << "        offered_qos_profiles: " << quoted(t.offered_qos_yaml) << "\n"
      << "        type_description_hash: \"\"\n"
      << "      message_count: " << (i < m.topic_counts.size() ? m.topic_counts[i] : 0) << "\n";
  }
  o << "  compression_format: \"\"\n  compression_mode: \"\"\n  relative_file_paths:\n";
  for (const auto& f : m.files) o << "    - " << quoted(f.relative_path) << "\n";
  o << "  files:\n";
  for (const auto& f : m.files) {
    o << "    - path: " << quoted(f.relative_path) << "\n"
      << "      starting_time:\n        nanoseconds_since_epoch: " << f.start_ns << "\n"
      << "      duration:\n        nanoseconds: "
      << (f.end_ns > f.start_ns ? f.end_ns - f.start_ns : 0) << "\n"
      << "      message_count: " << f.message_count << "\n";
  }
  if (m.custom_data.empty()) {
    o << "  custom_data: ~\n";
  } else {
    o << "  custom_data:\n";
    for (const auto& [k, v] : m.custom_data) o << "    " << k << ": " << quoted(v) << "\n";
  }
  o << "  ros_distro: " << kRosDistro << "\n";
  return o.str();
}

bool write_metadata_yaml(const std::string& dir, const BagMetadata& m, std::string& error) {
  const std::string text = format_metadata_yaml(m);
  const std::string tmp = dir + "/.metadata.yaml.tmp";
  const int fd = ::open(tmp.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0600);
  if (fd < 0) {
    error = tmp + ": " + std::strerror(errno);
    return false;
  }
  std::size_t done = 0;
  while (done < text.size()) {
    const ssize_t n = ::write(fd, text.data() + done, text.size() - done);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) {
      error = tmp + ": " + std::strerror(errno);
      ::close(fd);
      ::unlink(tmp.c_str());
      return false;
    }
    done += static_cast<std::size_t>(n);
  }
  ::close(fd);
  if (::rename(tmp.c_str(), (dir + "/metadata.yaml").c_str()) != 0) {
    error = dir + "/metadata.yaml: " + std::strerror(errno);
    ::unlink(tmp.c_str());
    return false;
  }
  return true;
}

}  // namespace satyrr::recorder
