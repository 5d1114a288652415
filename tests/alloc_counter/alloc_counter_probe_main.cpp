// alloc_counter_probe: a real satyrr::agent::LoopThread at 1 kHz for `cycles` cycles whose
// step allocates once, deliberately, at cycle `alloc_at` (-1: never), while the main thread
// allocates all along (unmarked). Run under LD_PRELOAD=libsatyrr_alloc_counter.so by
// alloc_counter_preload_test; prints whether the loop-step hooks are bound.
//   alloc_counter_probe CYCLES ALLOC_AT
#include <chrono>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <thread>
#include <vector>

#include "satyrr/agent/loop_thread.hpp"

extern "C" {
void satyrr_loop_step_begin() __attribute__((weak));
}

namespace {
void* volatile g_sink = nullptr;
}

int main(int argc, char** argv) {
  if (argc != 3) {
    std::fprintf(stderr, "usage: alloc_counter_probe CYCLES ALLOC_AT\n");
    return 2;
  }
  const auto cycles = std::strtoull(argv[1], nullptr, 10);
  const long long alloc_at = std::strtoll(argv[2], nullptr, 10);
  std::printf("hooks: %s\n", satyrr_loop_step_begin != nullptr ? "bound" : "absent");
  satyrr::RealtimeConfig rt;
  rt.lock_memory = false;
  satyrr::agent::LoopThread loop(1'000'000, rt, [&](std::uint64_t cycle, std::int64_t) {
    if (static_cast<long long>(cycle) == alloc_at) {
      g_sink = ::operator new(48);  // the deliberate allocation (positive control)
      ::operator delete(g_sink);
    }
  });
  loop.start();
  std::vector<std::string> churn;  // unmarked allocations on the main thread meanwhile
  while (loop.cycles() < cycles) {
    churn.emplace_back(64, 'x');
    if (churn.size() > 100) churn.clear();
    std::this_thread::sleep_for(std::chrono::microseconds(200));
  }
  loop.stop();
  std::printf("cycles: %llu\n", static_cast<unsigned long long>(loop.cycles()));
  return 0;
}
