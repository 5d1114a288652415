#pragma once
// A bag in rosbag2's "sqlite3" storage layout, schema version 4 (rosbag2 Jazzy's
// rosbag2_storage_sqlite3): tables `schema` (schema_version, ros_distro), `metadata`,
// `topics` (id, name, type, serialization_format "cdr", offered_qos_profiles,
// type_description_hash), `message_definitions` (topic_type, encoding "ros2idl",
// encoded_message_definition, type_description_hash) and `messages` (id, topic_id,
// timestamp = reception CLOCK_REALTIME ns, data = the sample's CDR bytes with their
// encapsulation header), index timestamp_idx. One addition, which rosbag2 readers ignore
// (they select the columns they know): messages.source_timestamp, the writer's DDS source
// stamp (SampleInfo.source_timestamp, ns). Beside the files: metadata.yaml in rosbag2's
// format version 8 (bag_metadata.hpp).
//
// A bag is a folder BAG/ with BAG_0.db3, BAG_1.db3, ...: a new file once the current one
// exceeds max_file_bytes (rotation). Files and folder are created mode 0600 / 0700 (a bag
// holds what DDS Security protected on the wire); WAL journal, synchronous=NORMAL: a
// committed batch survives the recorder's crash (kill -9). Not thread-safe: one writer
// thread. Status codes, no exceptions after open.
#include <sqlite3.h>

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "satyrr/recorder/bag_metadata.hpp"

namespace satyrr::recorder {

enum class BagStatus { kOk, kDiskFull, kIoError };
const char* bag_status_name(BagStatus s);

struct BagWriterConfig {
  std::string dir;                            // the bag folder; must not exist yet
  std::uint64_t max_file_bytes = 256u << 20;  // rotate after a commit once a file is this big
};

class BagWriter {
 public:
  BagWriter() = default;
  ~BagWriter();
  BagWriter(const BagWriter&) = delete;
  BagWriter& operator=(const BagWriter&) = delete;

  // Creates the folder and its first file; `error` says why not.
  bool open(const BagWriterConfig& cfg, const std::vector<BagTopic>& topics, std::string& error);
  // Appends one message to the open batch (a transaction, begun on demand). topic_index:
  // position in the open() list.
  BagStatus write(std::size_t topic_index, std::int64_t recv_stamp_ns, std::int64_t source_stamp_ns,
                  const std::uint8_t* data, std::size_t size);
  // Commits the batch; then rotates when the file is over its size. Rewrites metadata.yaml.
  BagStatus commit();
  // Commits what is open, checkpoints the WAL into the file, writes metadata.yaml. Idempotent.
  BagStatus close();

  const std::string& last_error() const { return error_; }
  std::uint64_t rows_committed(std::size_t topic_index) const {
    return topic_index < committed_.size() ? committed_[topic_index] : 0;
  }
  const BagMetadata& metadata() const { return meta_; }
  std::size_t file_count() const { return meta_.files.size(); }

 private:
  bool open_file(std::string& error);
  void close_file();
  BagStatus fail(int rc, const char* what);
  std::string file_path(std::size_t index) const;

  BagWriterConfig cfg_;
  std::vector<BagTopic> topics_;
  BagMetadata meta_;
  sqlite3* db_ = nullptr;
  sqlite3_stmt* insert_ = nullptr;
  bool in_batch_ = false;
  std::vector<std::uint64_t> batch_count_;  // per topic, rows in the open batch
  std::vector<std::uint64_t> committed_;    // per topic, rows committed (all files)
  std::int64_t batch_first_ns_ = 0, batch_last_ns_ = 0;
  std::string error_;
  std::string name_;  // the folder's base name: files are NAME_i.db3
};

}  // namespace satyrr::recorder
