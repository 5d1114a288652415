#pragma once
// Runs a periodic step on its own thread, named kLoopThreadName: applies the real-time
// settings to that thread only (after all DDS entities exist: their threads were made by
// create_dds_entities, satyrr/agent/dds_setup_thread.hpp), waits on an absolute deadline,
// calls step(), repeats until stop() — the read -> update -> write cycle of the agents lives
// inside `step`.
// Each cycle (step and timer bookkeeping, not the sleep) runs between the weak hooks
// satyrr_loop_step_begin() / satyrr_loop_step_end(), which instrumentation such as the
// allocation counter (tests/support, satyrr/testing/alloc_counter.h) defines.
#include <atomic>
#include <cstdint>
#include <functional>
#include <string>
#include <thread>
#include <vector>

#include "satyrr/common/loop_timer.hpp"
#include "satyrr/common/realtime.hpp"

namespace satyrr::agent {

inline constexpr const char* kLoopThreadName = "satyrr.loop";

class LoopThread {
 public:
  // step(cycle_index, deadline_mono_ns); must not allocate, lock, log or throw.
  using Step = std::function<void(std::uint64_t, std::int64_t)>;

  // Throws std::invalid_argument when rt.validate() does.
  LoopThread(std::int64_t period_ns, RealtimeConfig rt, Step step);
  ~LoopThread();
  void start();
  void stop();
  bool running() const { return running_.load(std::memory_order_acquire); }
  // Warnings from applying the real-time settings (available once started).
  std::vector<std::string> realtime_warnings() const;
  // Statistics snapshot: read after stop(), or approximately while running.
  LoopStats stats() const { return timer_.stats(); }
  std::uint64_t cycles() const { return cycles_.load(std::memory_order_relaxed); }
  std::uint64_t overruns() const { return overruns_.load(std::memory_order_relaxed); }

 private:
  void run();

  LoopTimer timer_;
  RealtimeConfig rt_;
  Step step_;
  std::thread thread_;
  std::atomic<bool> stop_{false};
  std::atomic<bool> running_{false};
  std::atomic<bool> started_{false};
  std::atomic<std::uint64_t> cycles_{0};
  std::atomic<std::uint64_t> overruns_{0};
  std::vector<std::string> warnings_;
};

}  // namespace satyrr::agent
