#pragma once
// The recorder's writer side: producers push RecordSamples into their own SPSC ring
// (wait-free; a full ring drops and counts); one writer thread (SCHED_OTHER, whatever its
// creator's policy) drains the rings into a BagWriter and commits a transaction every
// batch_period_s. A write error or a full disk (ENOSPC / SQLITE_FULL) stops recording with
// one message on stderr; producers keep pushing and the samples are counted as dropped, so
// whatever records never disturbs its host. Every count is per topic and reported.
#include <atomic>
#include <cstdint>
#include <memory>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

#include "satyrr/recorder/bag_writer.hpp"
#include "satyrr/recorder/record_sample.hpp"

namespace satyrr::recorder {

struct RecorderConfig {
  BagWriterConfig bag;
  double batch_period_s = 0.1;  // a kill -9 loses at most this much (plus the ring)
};

enum class RecorderState { recording, stopped_disk_full, stopped_write_error, closed };
const char* recorder_state_name(RecorderState s);

struct RecorderTopicCounts {
  std::string topic;
  std::uint64_t received = 0;       // pushed by the producers
  std::uint64_t written = 0;        // committed to the bag
  std::uint64_t dropped_ring = 0;   // ring full: the writer fell behind
  std::uint64_t dropped_write = 0;  // lost to a write error, a full disk, or after the stop
};

class Recorder {
 public:
  // Opens the bag (throws std::runtime_error naming the folder and why: setup only).
  Recorder(const RecorderConfig& cfg, const std::vector<BagTopic>& topics);
  ~Recorder();
  Recorder(const Recorder&) = delete;
  Recorder& operator=(const Recorder&) = delete;

  // One ring per producer thread; set-up only: before start() (std::logic_error after).
  RecordRing& add_producer();
  // Producer side: counts and pushes; false when the ring was full (counted). Wait-free.
  bool push(RecordRing& ring, const RecordSample& s) noexcept;
  // The index of topic `name` in this recorder's list (RecordSample::topic), -1 if none.
  int topic_index(const std::string& name) const;

  void start();
  // Drains the rings, commits, closes the bag (metadata.yaml complete). Idempotent.
  void stop();

  RecorderState state() const { return state_.load(std::memory_order_acquire); }
  std::string stop_message() const;  // why recording stopped (empty while recording)
  std::vector<RecorderTopicCounts> counts() const;
  const std::string& dir() const { return cfg_.bag.dir; }
  std::size_t file_count() const;  // after stop() (the writer thread owns the bag until then)

 private:
  void run();
  void drain(bool* wrote_any);
  void on_failure(BagStatus s);

  struct TopicCounters {
    std::atomic<std::uint64_t> received{0};
    std::atomic<std::uint64_t> dropped_ring{0};
    std::atomic<std::uint64_t> dropped_write{0};
    std::atomic<std::uint64_t> written{0};
  };

  RecorderConfig cfg_;
  std::vector<BagTopic> topics_;
  BagWriter writer_;
  std::vector<std::unique_ptr<RecordRing>> rings_;
  std::unique_ptr<TopicCounters[]> counters_;
  std::vector<std::uint64_t> uncommitted_;  // writer thread: rows in the open batch per topic
  std::atomic<RecorderState> state_{RecorderState::recording};
  std::atomic<bool> stop_{false};
  mutable std::mutex
      message_mutex_;  // writer thread and readers of stop_message(); never a producer
  std::string message_;
  std::thread thread_;
  bool closed_ = false;
};

}  // namespace satyrr::recorder
