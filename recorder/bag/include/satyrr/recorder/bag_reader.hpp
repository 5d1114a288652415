#pragma once
// Reads a bag written by BagWriter (or any rosbag2 sqlite3 bag of schema 3/4 whose
// definitions are ros2idl): its files BAG/BAG_0.db3, BAG_1.db3, ... in order (found by name,
// so a bag whose recorder was killed before it rewrote metadata.yaml still reads), its
// topics and stored definitions, and its messages in reception order within each file.
#include <sqlite3.h>

#include <cstddef>
#include <cstdint>
#include <functional>
#include <map>
#include <string>
#include <vector>

namespace satyrr::recorder {

struct BagReadTopic {
  std::string name;
  std::string type;
  std::string offered_qos_yaml;
};

struct BagMessage {
  std::size_t topic = 0;  // index in BagReader::topics()
  std::int64_t recv_stamp_ns = 0;
  std::int64_t source_stamp_ns = 0;
  const std::uint8_t* data = nullptr;
  std::size_t size = 0;
};

class BagReader {
 public:
  BagReader() = default;
  ~BagReader() = default;
  BagReader(const BagReader&) = delete;
  BagReader& operator=(const BagReader&) = delete;

  // `path`: the bag folder, or one .db3 file. False and `error` when it is no bag.
  bool open(const std::string& path, std::string& error);
  const std::vector<std::string>& files() const { return files_; }
  const std::vector<BagReadTopic>& topics() const { return topics_; }
  // The stored definition of a type (rosbag2 resource form), empty when none.
  std::string definition(const std::string& type) const;
  // Calls `f` for every message (files in order, each by timestamp); stops early when f
  // returns false. False and `error` on a database error.
  bool for_each(const std::function<bool(const BagMessage&)>& f, std::string& error) const;

 private:
  bool read_file_header(const std::string& file, std::string& error);

  std::vector<std::string> files_;
  std::vector<BagReadTopic> topics_;
  std::map<std::string, std::string> definitions_;
};

// Opens a database read-only (the caller closes it): for checks such as PRAGMA integrity_check.
sqlite3* open_bag_file_readonly(const std::string& file, std::string& error);

}  // namespace satyrr::recorder
