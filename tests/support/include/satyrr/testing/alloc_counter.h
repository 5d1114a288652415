#pragma once
// Allocation counter (libsatyrr_alloc_counter.so): interposes the C allocator (malloc,
// calloc, realloc, reallocarray, free, aligned_alloc, posix_memalign, memalign, valloc,
// pvalloc) and operator new / new[] (plain, nothrow, aligned), and counts, per thread, the
// calls made while that thread is inside a loop step, with the caller of the first ones.
//
// A thread is inside a step between satyrr_loop_step_begin() and satyrr_loop_step_end().
// satyrr::agent::LoopThread calls both around every cycle (step and timer bookkeeping)
// through weak references: they are no-ops unless this library is loaded, e.g.
//   LD_PRELOAD=libsatyrr_alloc_counter.so SATYRR_ALLOC_COUNTER_REPORT=/tmp/a-%p.yaml robot_agent
//   ...
// or linked into a test program. A thread's first marked step is counted apart (lazy
// initialisation is allowed there); every later one must not allocate.
//
// Environment:
//   SATYRR_ALLOC_COUNTER_REPORT=FILE  at exit, write the counts as YAML to FILE (%p: pid)
//   SATYRR_ALLOC_COUNTER_ABORT=1      abort() at the first allocation in a later step, so a
//                                     debugger or core dump shows who allocated
#include <stdint.h>

#ifdef __cplusplus
extern "C" {
#endif

// The loop-step hooks (the names are the contract with common/agent/src/loop_thread.cpp).
void satyrr_loop_step_begin(void);
void satyrr_loop_step_end(void);

typedef struct SatyrrAllocCounts {
  uint64_t marked_threads;          // threads that began at least one step
  uint64_t marked_steps;            // steps begun, all threads
  uint64_t first_step_allocations;  // allocations in each thread's first step
  uint64_t step_allocations;        // allocations in any later step: must be 0
  uint64_t step_bytes;              // bytes asked by those
  uint64_t step_frees;              // free() of a non-null pointer in a later step
  uint64_t unmarked_allocations;    // outside steps, or on threads that never mark (scale)
} SatyrrAllocCounts;

// The counts so far (any thread).
void satyrr_alloc_counter_read(SatyrrAllocCounts* out);

// One allocation in a later step; the first kSatyrrAllocEvents are kept.
enum { kSatyrrAllocEvents = 16 };
typedef struct SatyrrAllocEvent {
  uint64_t thread;  // 1, 2, ... in the order threads first began a step
  uint64_t step;    // that thread's step number, 1 = its first
  uint64_t size;
  const void* caller;  // return address inside the allocating function's caller
} SatyrrAllocEvent;
// Copies up to `max` kept events into `out`; returns how many were copied.
int satyrr_alloc_counter_events(SatyrrAllocEvent* out, int max);

#ifdef __cplusplus
}
#endif
