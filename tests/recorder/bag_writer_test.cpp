// BagWriter / BagReader / Recorder without DDS: the rosbag2 sqlite3 layout, file modes,
// rotation listed in metadata.yaml, and the writer thread's counts.
#include "satyrr/recorder/bag_writer.hpp"

#include <gtest/gtest.h>
#include <sqlite3.h>
#include <sys/stat.h>

#include <fstream>
#include <sstream>
#include <thread>

#include "satyrr/recorder/bag_reader.hpp"
#include "satyrr/recorder/recorder.hpp"
#include "satyrr/testing/process.hpp"

namespace {

using namespace satyrr::recorder;

std::vector<BagTopic> two_topics() {
  return {{"t/a", "m/A", "- history: 1\n", "module m { struct A { uint32 x; }; };"},
          {"t/b", "m/B", "- history: 1\n", "module m { struct B { double y; }; };"}};
}

std::string query_text(const std::string& file, const std::string& sql) {
  sqlite3* db = nullptr;
  EXPECT_EQ(sqlite3_open_v2(file.c_str(), &db, SQLITE_OPEN_READONLY, nullptr), SQLITE_OK);
  sqlite3_stmt* st = nullptr;
  std::string out;
  if (sqlite3_prepare_v2(db, sql.c_str(), -1, &st, nullptr) == SQLITE_OK) {
    while (sqlite3_step(st) == SQLITE_ROW) {
      for (int i = 0; i < sqlite3_column_count(st); ++i) {
        const unsigned char* t = sqlite3_column_text(st, i);
        out += (i ? "|" : "") + std::string(t ? reinterpret_cast<const char*>(t) : "NULL");
      }
      out += "\n";
    }
  } else {
    out = std::string("error: ") + sqlite3_errmsg(db);
  }
  sqlite3_finalize(st);
  sqlite3_close(db);
  return out;
}

unsigned mode_of(const std::string& p) {
  struct stat st {};
  ::stat(p.c_str(), &st);
  return st.st_mode & 0777;
}

TEST(BagWriter, when_a_bag_is_written_expect_the_rosbag2_sqlite3_schema_4_layout_and_mode_0600) {
  const std::string dir = satyrr::testing::make_temp_dir("bag_layout") + "/run1";
  BagWriter w;
  std::string error;
  ASSERT_TRUE(w.open({dir, 1u << 20}, two_topics(), error)) << error;
  const std::uint8_t a[] = {0, 1, 0, 0, 7, 0, 0, 0};
  ASSERT_EQ(w.write(0, 10, 5, a, sizeof a), BagStatus::kOk);
  ASSERT_EQ(w.write(1, 20, 15, a, sizeof a), BagStatus::kOk);
  ASSERT_EQ(w.close(), BagStatus::kOk);
  const std::string f = dir + "/run1_0.db3";
  EXPECT_EQ(query_text(f, "SELECT schema_version, ros_distro FROM schema"), "4|jazzy\n");
  EXPECT_EQ(query_text(f, "SELECT id, name, type, serialization_format FROM topics ORDER BY id"),
            "1|t/a|m/A|cdr\n2|t/b|m/B|cdr\n");
  EXPECT_EQ(query_text(f, "SELECT topic_type, encoding FROM message_definitions ORDER BY id"),
            "m/A|ros2idl\nm/B|ros2idl\n");
  EXPECT_EQ(
      query_text(
          f,
          "SELECT topic_id, timestamp, length(data), source_timestamp FROM messages ORDER BY id"),
      "1|10|8|5\n2|20|8|15\n");
  EXPECT_EQ(query_text(f, "SELECT name FROM sqlite_master WHERE type='index'"), "timestamp_idx\n");
  EXPECT_EQ(query_text(f, "PRAGMA integrity_check"), "ok\n");
  EXPECT_EQ(query_text(f, "SELECT metadata_version FROM metadata"), "8\n");
  EXPECT_EQ(mode_of(f), 0600U);
  EXPECT_EQ(mode_of(dir), 0700U);
  EXPECT_EQ(mode_of(dir + "/metadata.yaml"), 0600U);
  const std::string meta = satyrr::testing::read_file(dir + "/metadata.yaml");
  EXPECT_NE(meta.find("rosbag2_bagfile_information:\n  version: 8\n  storage_identifier: sqlite3"),
            std::string::npos)
      << meta;
  EXPECT_NE(meta.find("message_count: 2"), std::string::npos) << meta;
  EXPECT_NE(meta.find("- \"run1_0.db3\""), std::string::npos) << meta;
}

TEST(BagWriter, when_the_folder_exists_expect_open_refused_and_nothing_overwritten) {
  const std::string dir = satyrr::testing::make_temp_dir("bag_exists");
  BagWriter w;
  std::string error;
  EXPECT_FALSE(w.open({dir, 1u << 20}, two_topics(), error));
  EXPECT_NE(error.find("never overwritten"), std::string::npos) << error;
}

TEST(BagWriter, when_a_file_exceeds_its_size_expect_rotation_listed_and_every_message_read_back) {
  const std::string dir = satyrr::testing::make_temp_dir("bag_rotation") + "/rot";
  BagWriter w;
  std::string error;
  ASSERT_TRUE(w.open({dir, 64u * 1024u}, two_topics(), error)) << error;
  std::vector<std::uint8_t> blob(400, 0x5a);
  blob[0] = 0;
  blob[1] = 1;
  for (int i = 0; i < 2000; ++i) {
    ASSERT_EQ(w.write(static_cast<std::size_t>(i % 2), i, i, blob.data(), blob.size()),
              BagStatus::kOk);
    if (i % 50 == 49) {
      ASSERT_EQ(w.commit(), BagStatus::kOk) << w.last_error();
    }
  }
  ASSERT_EQ(w.close(), BagStatus::kOk);
  ASSERT_GE(w.file_count(), 3U);
  const std::string meta = satyrr::testing::read_file(dir + "/metadata.yaml");
  for (std::size_t i = 0; i < w.file_count(); ++i) {
    EXPECT_NE(meta.find("- \"rot_" + std::to_string(i) + ".db3\""), std::string::npos) << meta;
    EXPECT_EQ(mode_of(dir + "/rot_" + std::to_string(i) + ".db3"), 0600U);
  }
  BagReader r;
  ASSERT_TRUE(r.open(dir, error)) << error;
  EXPECT_EQ(r.files().size(), w.file_count());
  std::uint64_t n = 0;
  std::int64_t last = -1;
  bool ordered = true;
  ASSERT_TRUE(r.for_each(
      [&](const BagMessage& m) {
        ordered = ordered && m.recv_stamp_ns > last;
        last = m.recv_stamp_ns;
        ++n;
        return true;
      },
      error));
  EXPECT_EQ(n, 2000U);
  EXPECT_TRUE(ordered);
}

TEST(Recorder, when_producers_push_from_two_threads_expect_every_sample_committed_and_counted) {
  const std::string dir = satyrr::testing::make_temp_dir("recorder_counts") + "/bag";
  RecorderConfig cfg;
  cfg.bag.dir = dir;
  cfg.batch_period_s = 0.02;
  Recorder rec(cfg, two_topics());
  RecordRing& r0 = rec.add_producer();
  RecordRing& r1 = rec.add_producer();
  rec.start();
  const auto produce = [&rec](RecordRing& ring, std::uint16_t topic) {
    RecordSample s{};
    s.topic = topic;
    s.size = 8;
    s.data[1] = 1;
    for (int i = 0; i < 3000; ++i) {
      s.recv_stamp_ns = i;
      while (!rec.push(ring, s)) std::this_thread::yield();  // a full ring is counted, then retried
      if (i % 500 == 0) std::this_thread::sleep_for(std::chrono::milliseconds(1));
    }
  };
  std::thread a(produce, std::ref(r0), 0);
  std::thread b(produce, std::ref(r1), 1);
  a.join();
  b.join();
  rec.stop();
  ASSERT_EQ(rec.state(), RecorderState::closed) << rec.stop_message();
  const auto c = rec.counts();
  for (const auto& t : c) {
    EXPECT_EQ(t.written, 3000U) << t.topic;
    EXPECT_EQ(t.received, t.written + t.dropped_ring + t.dropped_write) << t.topic;
    EXPECT_EQ(t.dropped_write, 0U);
  }
  EXPECT_EQ(
      query_text(dir + "/bag_0.db3",
                 "SELECT topic_id, count(*) FROM messages GROUP BY topic_id ORDER BY topic_id"),
      "1|3000\n2|3000\n");
}

}  // namespace
