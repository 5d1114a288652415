#include "satyrr/agent/loop_thread.hpp"

#include <pthread.h>

// Instrumentation hooks around each cycle (tests/support's allocation counter defines them,
// e.g. loaded with LD_PRELOAD): weak references, null unless such a library is loaded.
extern "C" {
void satyrr_loop_step_begin() __attribute__((weak));
void satyrr_loop_step_end() __attribute__((weak));
}

namespace satyrr::agent {

LoopThread::LoopThread(std::int64_t period_ns, RealtimeConfig rt, Step step)
    : timer_(period_ns), rt_(std::move(rt)), step_(std::move(step)) {
  rt_.validate();
}

LoopThread::~LoopThread() { stop(); }

void LoopThread::start() {
  running_.store(true, std::memory_order_release);
  thread_ = std::thread([this] { run(); });
  while (!started_.load(std::memory_order_acquire)) std::this_thread::yield();
}

void LoopThread::stop() {
  stop_.store(true, std::memory_order_release);
  if (thread_.joinable()) thread_.join();
  running_.store(false, std::memory_order_release);
}

std::vector<std::string> LoopThread::realtime_warnings() const { return warnings_; }

void LoopThread::run() {
  pthread_setname_np(pthread_self(), kLoopThreadName);
  warnings_ = apply_realtime(rt_);
  started_.store(true, std::memory_order_release);
  timer_.start();
  std::uint64_t cycle = 0;
  while (!stop_.load(std::memory_order_acquire)) {
    timer_.wait();
    if (satyrr_loop_step_begin != nullptr) satyrr_loop_step_begin();
    step_(cycle++, timer_.deadline_ns());
    timer_.finish_step();
    cycles_.store(timer_.stats().cycles, std::memory_order_relaxed);
    overruns_.store(timer_.stats().overruns, std::memory_order_relaxed);
    if (satyrr_loop_step_end != nullptr) satyrr_loop_step_end();
  }
}

}  // namespace satyrr::agent
