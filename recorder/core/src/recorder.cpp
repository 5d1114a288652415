#include "satyrr/recorder/recorder.hpp"

#include <pthread.h>
#include <sched.h>

#include <chrono>
#include <cstdio>
#include <stdexcept>

namespace satyrr::recorder {

const char* recorder_state_name(RecorderState s) {
  switch (s) {
    case RecorderState::recording:
      return "recording";
    case RecorderState::stopped_disk_full:
      return "stopped (disk full)";
    case RecorderState::stopped_write_error:
      return "stopped (write error)";
    case RecorderState::closed:
      return "closed";
  }
  return "?";
}

Recorder::Recorder(const RecorderConfig& cfg, const std::vector<BagTopic>& topics)
    : cfg_(cfg),
      topics_(topics),
      counters_(new TopicCounters[topics.size()]),
      uncommitted_(topics.size(), 0) {
  if (!(cfg.batch_period_s > 0.0 && cfg.batch_period_s <= 10.0)) {
    throw std::runtime_error("recorder: batch_period_s must be in (0, 10] (got " +
                             std::to_string(cfg.batch_period_s) + ")");
  }
  std::string error;
  if (!writer_.open(cfg.bag, topics, error)) throw std::runtime_error("recorder: " + error);
}

Recorder::~Recorder() { stop(); }

RecordRing& Recorder::add_producer() {
  if (thread_.joinable() || closed_)
    throw std::logic_error("recorder: add_producer() after start()");
  rings_.push_back(std::make_unique<RecordRing>());
  return *rings_.back();
}

bool Recorder::push(RecordRing& ring, const RecordSample& s) noexcept {
  if (s.topic >= topics_.size()) return false;
  TopicCounters& c = counters_[s.topic];
  c.received.fetch_add(1, std::memory_order_relaxed);
  if (state_.load(std::memory_order_relaxed) != RecorderState::recording) {
    c.dropped_write.fetch_add(1, std::memory_order_relaxed);
    return false;
  }
  if (!ring.push(s)) {
    c.dropped_ring.fetch_add(1, std::memory_order_relaxed);
    return false;
  }
  return true;
}

int Recorder::topic_index(const std::string& name) const {
  for (std::size_t i = 0; i < topics_.size(); ++i) {
    if (topics_[i].name == name) return static_cast<int>(i);
  }
  return -1;
}

void Recorder::start() {
  if (thread_.joinable() || closed_) return;
  thread_ = std::thread([this] {
    // Threads inherit their creator's policy: an agent's set-up thread may be SCHED_FIFO.
    sched_param p{};
    p.sched_priority = 0;
    pthread_setschedparam(pthread_self(), SCHED_OTHER, &p);
    pthread_setname_np(pthread_self(), "satyrr-record");
    run();
  });
}

void Recorder::on_failure(BagStatus s) {
  for (std::size_t i = 0; i < uncommitted_.size(); ++i) {  // the open batch was rolled back
    counters_[i].dropped_write.fetch_add(uncommitted_[i], std::memory_order_relaxed);
    uncommitted_[i] = 0;
  }
  {
    std::lock_guard<std::mutex> lock(message_mutex_);
    message_ = std::string("recording stopped: ") + bag_status_name(s) + " (" +
               writer_.last_error() + "); bag " + cfg_.bag.dir +
               " holds every batch committed before";
  }
  state_.store(s == BagStatus::kDiskFull ? RecorderState::stopped_disk_full
                                         : RecorderState::stopped_write_error,
               std::memory_order_release);
  std::fprintf(stderr, "satyrr recorder: %s\n", stop_message().c_str());
}

void Recorder::drain(bool* wrote_any) {
  RecordSample s;
  for (auto& ring : rings_) {
    while (ring->pop(s)) {
      if (state_.load(std::memory_order_relaxed) != RecorderState::recording) {
        counters_[s.topic].dropped_write.fetch_add(1, std::memory_order_relaxed);
        continue;
      }
      const BagStatus st =
          writer_.write(s.topic, s.recv_stamp_ns, s.source_stamp_ns, s.data, s.size);
      if (st != BagStatus::kOk) {
        counters_[s.topic].dropped_write.fetch_add(1, std::memory_order_relaxed);
        on_failure(st);
        continue;
      }
      ++uncommitted_[s.topic];
      *wrote_any = true;
    }
  }
}

void Recorder::run() {
  using clock = std::chrono::steady_clock;
  const auto period = std::chrono::duration_cast<clock::duration>(
      std::chrono::duration<double>(cfg_.batch_period_s));
  auto next_commit = clock::now() + period;
  bool pending = false;
  const auto commit = [&] {
    if (!pending || state_.load() != RecorderState::recording) return;
    const BagStatus st = writer_.commit();
    if (st != BagStatus::kOk) {
      on_failure(st);
    } else {
      for (std::size_t i = 0; i < uncommitted_.size(); ++i) {
        counters_[i].written.fetch_add(uncommitted_[i], std::memory_order_relaxed);
        uncommitted_[i] = 0;
      }
    }
    pending = false;
  };
  while (!stop_.load(std::memory_order_acquire)) {
    drain(&pending);
    if (clock::now() >= next_commit) {
      commit();
      next_commit += period;
      if (next_commit < clock::now()) next_commit = clock::now() + period;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  drain(&pending);
  commit();
}

void Recorder::stop() {
  if (closed_) return;
  stop_.store(true, std::memory_order_release);
  if (thread_.joinable()) thread_.join();
  if (state_.load() == RecorderState::recording) {
    const BagStatus st = writer_.close();
    if (st != BagStatus::kOk) on_failure(st);
  } else {
    writer_.close();
  }
  if (state_.load() == RecorderState::recording) state_.store(RecorderState::closed);
  closed_ = true;
}

std::string Recorder::stop_message() const {
  std::lock_guard<std::mutex> lock(message_mutex_);
  return message_;
}

std::vector<RecorderTopicCounts> Recorder::counts() const {
  std::vector<RecorderTopicCounts> out;
  for (std::size_t i = 0; i < topics_.size(); ++i) {
    const TopicCounters& c = counters_[i];
    out.push_back({topics_[i].name, c.received.load(), c.written.load(), c.dropped_ring.load(),
                   c.dropped_write.load()});
  }
  return out;
}

std::size_t Recorder::file_count() const { return writer_.file_count(); }

}  // namespace satyrr::recorder
