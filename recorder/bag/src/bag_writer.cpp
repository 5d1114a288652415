#include "satyrr/recorder/bag_writer.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <map>

namespace satyrr::recorder {

const char* bag_status_name(BagStatus s) {
  switch (s) {
    case BagStatus::kOk:
      return "ok";
    case BagStatus::kDiskFull:
      return "disk full";
    case BagStatus::kIoError:
      return "write error";
  }
  return "?";
}

namespace {

const char* const kSchemaSql =
    "CREATE TABLE schema(schema_version INTEGER PRIMARY KEY, ros_distro TEXT NOT NULL);"
    "CREATE TABLE metadata(id INTEGER PRIMARY KEY, metadata_version INTEGER NOT NULL, metadata "
    "TEXT NOT NULL);"
    "CREATE TABLE topics(id INTEGER PRIMARY KEY, name TEXT NOT NULL, type TEXT NOT NULL,"
    " serialization_format TEXT NOT NULL, offered_qos_profiles TEXT NOT NULL, "
    "type_description_hash TEXT NOT NULL);"
    "CREATE TABLE message_definitions(id INTEGER PRIMARY KEY, topic_type TEXT NOT NULL, encoding "
    "TEXT NOT NULL,"
    " encoded_message_definition TEXT NOT NULL, type_description_hash TEXT NOT NULL);"
    "CREATE TABLE messages(id INTEGER PRIMARY KEY, topic_id INTEGER NOT NULL, timestamp INTEGER "
    "NOT NULL,"
    " data BLOB NOT NULL, source_timestamp INTEGER NOT NULL DEFAULT 0);"
    "CREATE INDEX timestamp_idx ON messages (timestamp ASC);";

std::uint64_t file_size(const std::string& path) {
  struct stat st {};
  return ::stat(path.c_str(), &st) == 0 ? static_cast<std::uint64_t>(st.st_size) : 0;
}

std::string base_name(std::string dir) {
  while (dir.size() > 1 && dir.back() == '/') dir.pop_back();
  const auto slash = dir.rfind('/');
  return slash == std::string::npos ? dir : dir.substr(slash + 1);
}

}  // namespace

BagWriter::~BagWriter() { close(); }

std::string BagWriter::file_path(std::size_t index) const {
  return cfg_.dir + "/" + name_ + "_" + std::to_string(index) + ".db3";
}

bool BagWriter::open(const BagWriterConfig& cfg, const std::vector<BagTopic>& topics,
                     std::string& error) {
  cfg_ = cfg;
  topics_ = topics;
  name_ = base_name(cfg.dir);
  meta_ = {};
  meta_.topics = topics;
  meta_.topic_counts.assign(topics.size(), 0);
  batch_count_.assign(topics.size(), 0);
  committed_.assign(topics.size(), 0);
  if (::mkdir(cfg.dir.c_str(), 0700) != 0) {
    error = cfg.dir + ": cannot create the bag folder: " + std::strerror(errno) +
            (errno == EEXIST ? " (a bag is never overwritten)" : "");
    return false;
  }
  return open_file(error);
}

bool BagWriter::open_file(std::string& error) {
  const std::string path = file_path(meta_.files.size());
  // Created here with mode 0600, so SQLite (which gives its -wal and -shm files the database
  // file's mode) never makes a world-readable file, whatever the umask.
  const int fd = ::open(path.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0600);
  if (fd < 0) {
    error = path + ": " + std::strerror(errno);
    return false;
  }
  ::close(fd);
  if (sqlite3_open_v2(path.c_str(), &db_, SQLITE_OPEN_READWRITE, nullptr) != SQLITE_OK) {
    error = path + ": " + (db_ ? sqlite3_errmsg(db_) : "cannot open");
    close_file();
    return false;
  }
  std::string sql = std::string("PRAGMA journal_mode=WAL; PRAGMA synchronous=NORMAL;") + kSchemaSql;
  char* msg = nullptr;
  if (sqlite3_exec(db_, sql.c_str(), nullptr, nullptr, &msg) != SQLITE_OK) {
    error = path + ": " + (msg ? msg : "schema");
    sqlite3_free(msg);
    close_file();
    return false;
  }
  sqlite3_stmt* st = nullptr;
  bool ok = sqlite3_exec(db_, "BEGIN", nullptr, nullptr, nullptr) == SQLITE_OK;
  ok = ok && sqlite3_prepare_v2(db_, "INSERT INTO schema(schema_version, ros_distro) VALUES (?, ?)",
                                -1, &st, nullptr) == SQLITE_OK;
  if (ok) {
    sqlite3_bind_int(st, 1, kRosbag2SqliteSchemaVersion);
    sqlite3_bind_text(st, 2, kRosDistro, -1, SQLITE_STATIC);
    ok = sqlite3_step(st) == SQLITE_DONE;
  }
  sqlite3_finalize(st);
  st = nullptr;
  ok = ok && sqlite3_prepare_v2(
                 db_,
                 "INSERT INTO topics(id, name, type, serialization_format, offered_qos_profiles,"
                 " type_description_hash) VALUES (?, ?, ?, 'cdr', ?, '')",
                 -1, &st, nullptr) == SQLITE_OK;
  for (std::size_t i = 0; ok && i < topics_.size(); ++i) {
    sqlite3_bind_int64(st, 1, static_cast<sqlite3_int64>(i + 1));
    sqlite3_bind_text(st, 2, topics_[i].name.c_str(), -1, SQLITE_TRANSIENT);
    sqlite3_bind_text(st, 3, topics_[i].type.c_str(), -1, SQLITE_TRANSIENT);
    sqlite3_bind_text(st, 4, topics_[i].offered_qos_yaml.c_str(), -1, SQLITE_TRANSIENT);
    ok = sqlite3_step(st) == SQLITE_DONE;
    sqlite3_reset(st);
  }
  sqlite3_finalize(st);
  st = nullptr;
  ok = ok && sqlite3_prepare_v2(
                 db_,
                 "INSERT INTO message_definitions(topic_type, encoding, encoded_message_definition,"
                 " type_description_hash) VALUES (?, 'ros2idl', ?, '')",
                 -1, &st, nullptr) == SQLITE_OK;
  std::map<std::string, bool> seen;
  for (std::size_t i = 0; ok && i < topics_.size(); ++i) {
    if (seen[topics_[i].type]) continue;
    seen[topics_[i].type] = true;
    sqlite3_bind_text(st, 1, topics_[i].type.c_str(), -1, SQLITE_TRANSIENT);
    sqlite3_bind_text(st, 2, topics_[i].idl_definition.c_str(), -1, SQLITE_TRANSIENT);
    ok = sqlite3_step(st) == SQLITE_DONE;
    sqlite3_reset(st);
  }
  sqlite3_finalize(st);
  ok = ok && sqlite3_exec(db_, "COMMIT", nullptr, nullptr, nullptr) == SQLITE_OK;
  ok = ok &&
       sqlite3_prepare_v2(
           db_,
           "INSERT INTO messages(topic_id, timestamp, data, source_timestamp) VALUES (?, ?, ?, ?)",
           -1, &insert_, nullptr) == SQLITE_OK;
  if (!ok) {
    error = path + ": " + sqlite3_errmsg(db_);
    close_file();
    return false;
  }
  meta_.files.push_back({base_name(path), 0, 0, 0});
  return true;
}

void BagWriter::close_file() {
  if (insert_ != nullptr) sqlite3_finalize(insert_);
  insert_ = nullptr;
  if (db_ != nullptr) {
    // Moves the WAL into the database file and removes it: the closed file stands alone.
    sqlite3_wal_checkpoint_v2(db_, nullptr, SQLITE_CHECKPOINT_TRUNCATE, nullptr, nullptr);
    sqlite3_close_v2(db_);
  }
  db_ = nullptr;
}

BagStatus BagWriter::fail(int rc, const char* what) {
  error_ = std::string(what) + ": " + (db_ ? sqlite3_errmsg(db_) : sqlite3_errstr(rc));
  if (in_batch_ && db_ != nullptr) sqlite3_exec(db_, "ROLLBACK", nullptr, nullptr, nullptr);
  in_batch_ = false;
  for (auto& c : batch_count_) c = 0;
  const int primary = rc & 0xff;
  return primary == SQLITE_FULL ? BagStatus::kDiskFull : BagStatus::kIoError;
}

BagStatus BagWriter::write(std::size_t topic_index, std::int64_t recv_stamp_ns,
                           std::int64_t source_stamp_ns, const std::uint8_t* data,
                           std::size_t size) {
  if (db_ == nullptr || topic_index >= topics_.size()) return BagStatus::kIoError;
  if (!in_batch_) {
    const int rc = sqlite3_exec(db_, "BEGIN", nullptr, nullptr, nullptr);
    if (rc != SQLITE_OK) return fail(rc, "begin");
    in_batch_ = true;
    batch_first_ns_ = recv_stamp_ns;
  }
  sqlite3_bind_int64(insert_, 1, static_cast<sqlite3_int64>(topic_index + 1));
  sqlite3_bind_int64(insert_, 2, recv_stamp_ns);
  sqlite3_bind_blob(insert_, 3, data, static_cast<int>(size), SQLITE_STATIC);
  sqlite3_bind_int64(insert_, 4, source_stamp_ns);
  const int rc = sqlite3_step(insert_);
  sqlite3_reset(insert_);
  if (rc != SQLITE_DONE) return fail(rc, "insert");
  ++batch_count_[topic_index];
  if (recv_stamp_ns < batch_first_ns_) batch_first_ns_ = recv_stamp_ns;
  if (recv_stamp_ns > batch_last_ns_) batch_last_ns_ = recv_stamp_ns;
  return BagStatus::kOk;
}

BagStatus BagWriter::commit() {
  if (db_ == nullptr) return BagStatus::kIoError;
  if (!in_batch_) return BagStatus::kOk;
  const int rc = sqlite3_exec(db_, "COMMIT", nullptr, nullptr, nullptr);
  if (rc != SQLITE_OK) return fail(rc, "commit");
  in_batch_ = false;
  std::uint64_t n = 0;
  for (std::size_t i = 0; i < batch_count_.size(); ++i) {
    committed_[i] += batch_count_[i];
    meta_.topic_counts[i] += batch_count_[i];
    n += batch_count_[i];
    batch_count_[i] = 0;
  }
  auto& f = meta_.files.back();
  if (f.message_count == 0) f.start_ns = batch_first_ns_;
  f.end_ns = batch_last_ns_;
  f.message_count += n;
  if (meta_.message_count == 0) meta_.start_ns = batch_first_ns_;
  meta_.end_ns = batch_last_ns_;
  meta_.message_count += n;
  const std::string path = file_path(meta_.files.size() - 1);
  if (file_size(path) + file_size(path + "-wal") >= cfg_.max_file_bytes) {
    close_file();
    std::string err;
    if (!open_file(err)) {
      error_ = err;
      return err.find("No space") != std::string::npos ? BagStatus::kDiskFull : BagStatus::kIoError;
    }
  }
  std::string err;
  if (!write_metadata_yaml(cfg_.dir, meta_, err)) {
    error_ = err;
    return err.find("No space") != std::string::npos ? BagStatus::kDiskFull : BagStatus::kIoError;
  }
  return BagStatus::kOk;
}

BagStatus BagWriter::close() {
  if (db_ == nullptr) return BagStatus::kOk;
  BagStatus s = commit();
  if (db_ != nullptr) {
    // rosbag2 keeps the bag's metadata in the file too (metadata table, the YAML text).
    sqlite3_stmt* st = nullptr;
    if (sqlite3_prepare_v2(db_, "INSERT INTO metadata(metadata_version, metadata) VALUES (?, ?)",
                           -1, &st, nullptr) == SQLITE_OK) {
      const std::string yaml = format_metadata_yaml(meta_);
      sqlite3_bind_int(st, 1, kRosbag2MetadataVersion);
      sqlite3_bind_text(st, 2, yaml.c_str(), -1, SQLITE_TRANSIENT);
      sqlite3_step(st);
    }
    sqlite3_finalize(st);
  }
  close_file();
  std::string err;
  if (!write_metadata_yaml(cfg_.dir, meta_, err) && s == BagStatus::kOk) {
    error_ = err;
    s = BagStatus::kIoError;
  }
  return s;
}

}  // namespace satyrr::recorder
