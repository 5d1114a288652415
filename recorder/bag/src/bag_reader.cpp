#include "satyrr/recorder/bag_reader.hpp"

#include <sys/stat.h>

#include <memory>

namespace satyrr::recorder {

namespace {

bool is_file(const std::string& p) {
  struct stat st {};
  return ::stat(p.c_str(), &st) == 0 && S_ISREG(st.st_mode);
}
bool is_dir(const std::string& p) {
  struct stat st {};
  return ::stat(p.c_str(), &st) == 0 && S_ISDIR(st.st_mode);
}

struct DbCloser {
  void operator()(sqlite3* d) const { sqlite3_close_v2(d); }
};
struct StmtCloser {
  void operator()(sqlite3_stmt* s) const { sqlite3_finalize(s); }
};
using Db = std::unique_ptr<sqlite3, DbCloser>;
using Stmt = std::unique_ptr<sqlite3_stmt, StmtCloser>;

std::string text_col(sqlite3_stmt* s, int i) {
  const unsigned char* t = sqlite3_column_text(s, i);
  return t ? reinterpret_cast<const char*>(t) : "";
}

bool has_column(sqlite3* db, const char* table, const char* column) {
  sqlite3_stmt* raw = nullptr;
  const std::string sql = std::string("PRAGMA table_info(") + table + ")";
  if (sqlite3_prepare_v2(db, sql.c_str(), -1, &raw, nullptr) != SQLITE_OK) return false;
  Stmt st(raw);
  while (sqlite3_step(raw) == SQLITE_ROW) {
    if (text_col(raw, 1) == column) return true;
  }
  return false;
}

}  // namespace

sqlite3* open_bag_file_readonly(const std::string& file, std::string& error) {
  sqlite3* db = nullptr;
  // Read-only first: it reads the WAL of a recorder that was killed as long as its -shm exists.
  if (sqlite3_open_v2(file.c_str(), &db, SQLITE_OPEN_READONLY, nullptr) == SQLITE_OK &&
      sqlite3_exec(db, "SELECT count(*) FROM sqlite_master", nullptr, nullptr, nullptr) ==
          SQLITE_OK) {
    return db;
  }
  sqlite3_close_v2(db);
  db = nullptr;
  // A WAL without its -shm (a killed recorder on another host's copy): a read-write open
  // recovers it (the committed batches; nothing uncommitted).
  if (sqlite3_open_v2(file.c_str(), &db, SQLITE_OPEN_READWRITE, nullptr) != SQLITE_OK) {
    error = file + ": " + (db ? sqlite3_errmsg(db) : "cannot open");
    sqlite3_close_v2(db);
    return nullptr;
  }
  return db;
}

bool BagReader::open(const std::string& path, std::string& error) {
  files_.clear();
  topics_.clear();
  definitions_.clear();
  if (is_file(path)) {
    files_.push_back(path);
  } else if (is_dir(path)) {
    std::string dir = path;
    while (dir.size() > 1 && dir.back() == '/') dir.pop_back();
    const auto slash = dir.rfind('/');
    const std::string name = slash == std::string::npos ? dir : dir.substr(slash + 1);
    for (int i = 0;; ++i) {
      const std::string f = dir + "/" + name + "_" + std::to_string(i) + ".db3";
      if (!is_file(f)) break;
      files_.push_back(f);
    }
    if (files_.empty()) {
      error = path + ": no " + name + "_0.db3 in it: not a bag";
      return false;
    }
  } else {
    error = path + ": no such bag (folder or .db3 file)";
    return false;
  }
  return read_file_header(files_.front(), error);
}

bool BagReader::read_file_header(const std::string& file, std::string& error) {
  Db db(open_bag_file_readonly(file, error));
  if (!db) return false;
  sqlite3_stmt* raw = nullptr;
  if (sqlite3_prepare_v2(db.get(),
                         "SELECT id, name, type, offered_qos_profiles FROM topics ORDER BY id", -1,
                         &raw, nullptr) != SQLITE_OK) {
    error = file + ": " + sqlite3_errmsg(db.get()) + " (not a rosbag2 sqlite3 file)";
    return false;
  }
  Stmt st(raw);
  int rc = 0;
  while ((rc = sqlite3_step(raw)) == SQLITE_ROW) {
    const auto id = sqlite3_column_int64(raw, 0);
    if (id != static_cast<sqlite3_int64>(topics_.size() + 1)) {
      error = file + ": topic ids are not 1..n";
      return false;
    }
    topics_.push_back({text_col(raw, 1), text_col(raw, 2), text_col(raw, 3)});
  }
  if (rc != SQLITE_DONE) {
    error = file + ": " + sqlite3_errmsg(db.get());
    return false;
  }
  if (sqlite3_prepare_v2(
          db.get(),
          "SELECT topic_type, encoding, encoded_message_definition FROM message_definitions", -1,
          &raw, nullptr) == SQLITE_OK) {
    Stmt defs(raw);
    while (sqlite3_step(raw) == SQLITE_ROW) {
      if (text_col(raw, 1) == "ros2idl") definitions_[text_col(raw, 0)] = text_col(raw, 2);
    }
  }
  return true;
}

std::string BagReader::definition(const std::string& type) const {
  const auto it = definitions_.find(type);
  return it == definitions_.end() ? std::string() : it->second;
}

bool BagReader::for_each(const std::function<bool(const BagMessage&)>& f,
                         std::string& error) const {
  for (const auto& file : files_) {
    Db db(open_bag_file_readonly(file, error));
    if (!db) return false;
    const bool source = has_column(db.get(), "messages", "source_timestamp");
    const std::string sql = std::string("SELECT topic_id, timestamp, data, ") +
                            (source ? "source_timestamp" : "0") +
                            " FROM messages ORDER BY timestamp, id";
    sqlite3_stmt* raw = nullptr;
    if (sqlite3_prepare_v2(db.get(), sql.c_str(), -1, &raw, nullptr) != SQLITE_OK) {
      error = file + ": " + sqlite3_errmsg(db.get());
      return false;
    }
    Stmt st(raw);
    int rc = 0;
    while ((rc = sqlite3_step(raw)) == SQLITE_ROW) {
      BagMessage m;
      const auto id = sqlite3_column_int64(raw, 0);
      if (id < 1 || id > static_cast<sqlite3_int64>(topics_.size())) continue;
      m.topic = static_cast<std::size_t>(id - 1);
      m.recv_stamp_ns = sqlite3_column_int64(raw, 1);
      m.data = static_cast<const std::uint8_t*>(sqlite3_column_blob(raw, 2));
      m.size = static_cast<std::size_t>(sqlite3_column_bytes(raw, 2));
      m.source_stamp_ns = sqlite3_column_int64(raw, 3);
      if (!f(m)) return true;
    }
    if (rc != SQLITE_DONE) {
      error = file + ": " + sqlite3_errmsg(db.get());
      return false;
    }
  }
  return true;
}

}  // namespace satyrr::recorder
