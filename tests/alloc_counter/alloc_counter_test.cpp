// The allocation counter linked into this test (its malloc interposes the process's): what
// it counts on marked and unmarked threads, and that the real LoopThread marks its cycles.
#include "satyrr/testing/alloc_counter.h"

#include <gtest/gtest.h>

#include <atomic>
#include <cstdint>
#include <cstdlib>
#include <thread>

#include "satyrr/agent/loop_thread.hpp"

namespace {

void* volatile g_sink = nullptr;

void allocate_once() {
  g_sink = ::operator new(40);
  ::operator delete(g_sink);
}

SatyrrAllocCounts counts() {
  SatyrrAllocCounts c{};
  satyrr_alloc_counter_read(&c);
  return c;
}

satyrr::RealtimeConfig no_realtime() {
  satyrr::RealtimeConfig rt;
  rt.lock_memory = false;
  return rt;
}

TEST(AllocCounter,
     allocation_in_a_later_step_of_a_marked_thread_is_counted_with_its_step_and_size) {
  std::thread t([] {
    satyrr_loop_step_begin();  // first step: lazy initialisation is allowed
    allocate_once();
    satyrr_loop_step_end();
    const SatyrrAllocCounts before = counts();
    satyrr_loop_step_begin();
    satyrr_loop_step_end();
    satyrr_loop_step_begin();
    allocate_once();  // step 3
    satyrr_loop_step_end();
    allocate_once();  // between steps: not in a step
    const SatyrrAllocCounts after = counts();
    EXPECT_EQ(after.step_allocations - before.step_allocations, 1U);
    EXPECT_EQ(after.step_bytes - before.step_bytes, 40U);
    EXPECT_EQ(after.step_frees - before.step_frees, 1U);
    EXPECT_GE(before.first_step_allocations, 1U);
    EXPECT_EQ(after.marked_steps - before.marked_steps, 2U);
  });
  t.join();
  SatyrrAllocEvent ev[kSatyrrAllocEvents];
  const int n = satyrr_alloc_counter_events(ev, kSatyrrAllocEvents);
  ASSERT_GE(n, 1);
  EXPECT_EQ(ev[n - 1].step, 3U);
  EXPECT_EQ(ev[n - 1].size, 40U);
  EXPECT_NE(ev[n - 1].caller, nullptr);
}

TEST(AllocCounter, allocations_of_unmarked_threads_are_not_counted_as_step_allocations) {
  std::atomic<bool> go{false};
  std::atomic<bool> marked_done{false};
  // One thread sits inside a step (and does not allocate) while another one allocates.
  std::thread marked([&] {
    satyrr_loop_step_begin();
    satyrr_loop_step_end();
    satyrr_loop_step_begin();
    go = true;
    while (!marked_done) std::this_thread::yield();
    satyrr_loop_step_end();
  });
  while (!go) std::this_thread::yield();
  const SatyrrAllocCounts before = counts();
  std::thread unmarked([] {
    for (int i = 0; i < 100; ++i) allocate_once();
  });
  unmarked.join();
  for (int i = 0; i < 100; ++i) allocate_once();  // this thread never marks either
  const SatyrrAllocCounts after = counts();
  marked_done = true;
  marked.join();
  EXPECT_EQ(after.step_allocations, before.step_allocations);
  EXPECT_GE(after.unmarked_allocations - before.unmarked_allocations, 200U);
}

TEST(AllocCounter,
     loop_thread_marks_every_cycle_and_a_deliberate_allocation_in_its_step_is_counted) {
  const SatyrrAllocCounts before = counts();
  std::atomic<std::uint64_t> last_cycle{0};
  satyrr::agent::LoopThread loop(1'000'000, no_realtime(), [&](std::uint64_t cycle, std::int64_t) {
    if (cycle == 20) allocate_once();
    last_cycle.store(cycle);
  });
  loop.start();
  while (loop.cycles() < 50) std::this_thread::sleep_for(std::chrono::milliseconds(1));
  loop.stop();
  const SatyrrAllocCounts after = counts();
  EXPECT_EQ(after.marked_threads - before.marked_threads, 1U);
  EXPECT_EQ(after.marked_steps - before.marked_steps, loop.cycles());
  EXPECT_EQ(after.step_allocations - before.step_allocations, 1U) << "the deliberate allocation";
}

TEST(AllocCounter, loop_thread_with_an_allocation_free_step_counts_zero) {
  const SatyrrAllocCounts before = counts();
  std::uint64_t sum = 0;
  satyrr::agent::LoopThread loop(1'000'000, no_realtime(),
                                 [&](std::uint64_t cycle, std::int64_t) { sum += cycle; });
  loop.start();
  while (loop.cycles() < 50) std::this_thread::sleep_for(std::chrono::milliseconds(1));
  loop.stop();
  const SatyrrAllocCounts after = counts();
  EXPECT_GE(after.marked_steps - before.marked_steps, 50U);
  EXPECT_EQ(after.step_allocations - before.step_allocations, 0U)
      << "LoopThread's own cycle allocates";
}

}  // namespace
