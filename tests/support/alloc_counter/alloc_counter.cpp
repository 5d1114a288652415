// libsatyrr_alloc_counter.so: see satyrr/testing/alloc_counter.h. Calls glibc's own
// allocator entry points (__libc_malloc, ...), so it never recurses and needs no dlsym;
// its thread-local state uses the initial-exec TLS model, so reading it never allocates.
#include "satyrr/testing/alloc_counter.h"

#include <dlfcn.h>
#include <fcntl.h>
#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <new>

extern "C" {
void* __libc_malloc(size_t size);
void* __libc_calloc(size_t n, size_t size);
void* __libc_realloc(void* p, size_t size);
void __libc_free(void* p);
void* __libc_memalign(size_t alignment, size_t size);
void* __libc_valloc(size_t size);
void* __libc_pvalloc(size_t size);
}

namespace {

// Initial-exec TLS: a fixed offset from the thread pointer, no __tls_get_addr (which may
// allocate) on first use.
constinit thread_local bool t_in_step __attribute__((tls_model("initial-exec"))) = false;
constinit thread_local std::uint64_t t_steps __attribute__((tls_model("initial-exec"))) =
    0;  // steps begun
constinit thread_local std::uint64_t t_thread __attribute__((tls_model("initial-exec"))) =
    0;  // 0: never marked

std::atomic<std::uint64_t> g_threads{0}, g_steps{0}, g_first{0}, g_step_allocs{0}, g_step_bytes{0},
    g_step_frees{0}, g_unmarked{0};
std::atomic<int> g_event_slots{0};
SatyrrAllocEvent g_events[kSatyrrAllocEvents];
std::atomic<int> g_events_done[kSatyrrAllocEvents];
bool g_abort = false;

__attribute__((noinline)) void count_allocation(std::size_t size, const void* caller) noexcept {
  if (!t_in_step) {
    g_unmarked.fetch_add(1, std::memory_order_relaxed);
    return;
  }
  if (t_steps <= 1) {
    g_first.fetch_add(1, std::memory_order_relaxed);
    return;
  }
  g_step_allocs.fetch_add(1, std::memory_order_relaxed);
  g_step_bytes.fetch_add(size, std::memory_order_relaxed);
  const int slot = g_event_slots.fetch_add(1, std::memory_order_relaxed);
  if (slot < kSatyrrAllocEvents) {
    g_events[slot] = {t_thread, t_steps, size, caller};
    g_events_done[slot].store(1, std::memory_order_release);
  }
  if (g_abort) std::abort();
}

__attribute__((constructor)) void read_options() {
  const char* a = std::getenv("SATYRR_ALLOC_COUNTER_ABORT");
  g_abort = a != nullptr && a[0] == '1';
}

// "%p" in the path becomes the pid. No allocation: fixed buffers, write(2).
void report_path(char* out, std::size_t cap, const char* pattern) {
  std::size_t n = 0;
  for (const char* p = pattern; *p != '\0' && n + 1 < cap; ++p) {
    if (p[0] == '%' && p[1] == 'p') {
      n += static_cast<std::size_t>(
          std::snprintf(out + n, cap - n, "%d", static_cast<int>(getpid())));
      ++p;
    } else {
      out[n++] = *p;
    }
  }
  out[n < cap ? n : cap - 1] = '\0';
}

__attribute__((destructor)) void write_report() {
  const char* pattern = std::getenv("SATYRR_ALLOC_COUNTER_REPORT");
  if (pattern == nullptr || pattern[0] == '\0') return;
  char path[4096];
  report_path(path, sizeof path, pattern);
  const int fd = open(path, O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
  if (fd < 0) return;
  SatyrrAllocCounts c{};
  satyrr_alloc_counter_read(&c);
  char buf[8192];
  int n = std::snprintf(
      buf, sizeof buf,
      "alloc_counter:\n  pid: %d\n  marked_threads: %llu\n  marked_steps: %llu\n"
      "  first_step_allocations: %llu\n  step_allocations: %llu\n  step_bytes: %llu\n"
      "  step_frees: %llu\n  unmarked_allocations: %llu\n  events:%s\n",
      static_cast<int>(getpid()), static_cast<unsigned long long>(c.marked_threads),
      static_cast<unsigned long long>(c.marked_steps),
      static_cast<unsigned long long>(c.first_step_allocations),
      static_cast<unsigned long long>(c.step_allocations),
      static_cast<unsigned long long>(c.step_bytes), static_cast<unsigned long long>(c.step_frees),
      static_cast<unsigned long long>(c.unmarked_allocations), c.step_allocations ? "" : " []");
  SatyrrAllocEvent ev[kSatyrrAllocEvents];
  const int k = satyrr_alloc_counter_events(ev, kSatyrrAllocEvents);
  for (int i = 0; i < k && n > 0 && n < static_cast<int>(sizeof buf); ++i) {
    Dl_info info{};
    const bool named = dladdr(ev[i].caller, &info) != 0 && info.dli_fname != nullptr;
    const auto offset =
        named ? static_cast<unsigned long long>(static_cast<const char*>(ev[i].caller) -
                                                static_cast<const char*>(info.dli_fbase))
              : 0ULL;
    n += std::snprintf(
        buf + n, sizeof buf - static_cast<std::size_t>(n),
        "    - {thread: %llu, step: %llu, size: %llu, caller: \"%s+0x%llx\", symbol: \"%s\"}\n",
        static_cast<unsigned long long>(ev[i].thread), static_cast<unsigned long long>(ev[i].step),
        static_cast<unsigned long long>(ev[i].size), named ? info.dli_fname : "?", offset,
        named && info.dli_sname ? info.dli_sname : "?");
  }
  if (n > static_cast<int>(sizeof buf)) n = static_cast<int>(sizeof buf);
  for (int done = 0; n > 0 && done < n;) {
    const ssize_t w = write(fd, buf + done, static_cast<std::size_t>(n - done));
    if (w <= 0) break;
    done += static_cast<int>(w);
  }
  close(fd);
}

}  // namespace

extern "C" {

void satyrr_loop_step_begin(void) {
  if (t_thread == 0) t_thread = g_threads.fetch_add(1, std::memory_order_relaxed) + 1;
  ++t_steps;
  g_steps.fetch_add(1, std::memory_order_relaxed);
  t_in_step = true;
}

void satyrr_loop_step_end(void) { t_in_step = false; }

void satyrr_alloc_counter_read(SatyrrAllocCounts* out) {
  out->marked_threads = g_threads.load(std::memory_order_relaxed);
  out->marked_steps = g_steps.load(std::memory_order_relaxed);
  out->first_step_allocations = g_first.load(std::memory_order_relaxed);
  out->step_allocations = g_step_allocs.load(std::memory_order_relaxed);
  out->step_bytes = g_step_bytes.load(std::memory_order_relaxed);
  out->step_frees = g_step_frees.load(std::memory_order_relaxed);
  out->unmarked_allocations = g_unmarked.load(std::memory_order_relaxed);
}

int satyrr_alloc_counter_events(SatyrrAllocEvent* out, int max) {
  int n = 0;
  const int kept = g_event_slots.load(std::memory_order_relaxed);
  for (int i = 0; i < kept && i < kSatyrrAllocEvents && n < max; ++i) {
    if (g_events_done[i].load(std::memory_order_acquire) != 0) out[n++] = g_events[i];
  }
  return n;
}

// The allocator entry points.
void* malloc(size_t size) noexcept {
  count_allocation(size, __builtin_return_address(0));
  return __libc_malloc(size);
}

void* calloc(size_t n, size_t size) noexcept {
  count_allocation(n * size, __builtin_return_address(0));
  return __libc_calloc(n, size);
}

void* realloc(void* p, size_t size) noexcept {
  count_allocation(size, __builtin_return_address(0));
  return __libc_realloc(p, size);
}

void* reallocarray(void* p, size_t n, size_t size) noexcept {
  count_allocation(n * size, __builtin_return_address(0));
  size_t total = 0;
  if (__builtin_mul_overflow(n, size, &total)) {
    errno = ENOMEM;
    return nullptr;
  }
  return __libc_realloc(p, total);
}

void free(void* p) noexcept {
  if (p != nullptr && t_in_step && t_steps > 1)
    g_step_frees.fetch_add(1, std::memory_order_relaxed);
  __libc_free(p);
}

void* memalign(size_t alignment, size_t size) noexcept {
  count_allocation(size, __builtin_return_address(0));
  return __libc_memalign(alignment, size);
}

void* aligned_alloc(size_t alignment, size_t size) noexcept {
  count_allocation(size, __builtin_return_address(0));
  return __libc_memalign(alignment, size);
}

int posix_memalign(void** out, size_t alignment, size_t size) noexcept {
  count_allocation(size, __builtin_return_address(0));
  if (alignment % sizeof(void*) != 0 || (alignment & (alignment - 1)) != 0) return EINVAL;
  void* p = __libc_memalign(alignment, size);
  if (p == nullptr) return ENOMEM;
  *out = p;
  return 0;
}

void* valloc(size_t size) noexcept {
  count_allocation(size, __builtin_return_address(0));
  return __libc_valloc(size);
}

void* pvalloc(size_t size) noexcept {
  count_allocation(size, __builtin_return_address(0));
  return __libc_pvalloc(size);
}

}  // extern "C"

// operator new and new[] too (libstdc++'s would call malloc, and the caller recorded would
// be libstdc++): the caller is then the code that allocated. The deletes stay libstdc++'s,
// which free() through the counter above.
namespace {
void* new_or_throw(std::size_t size, const void* caller) {
  count_allocation(size, caller);
  void* p = __libc_malloc(size == 0 ? 1 : size);
  if (p == nullptr) throw std::bad_alloc();
  return p;
}
void* aligned_new_or_throw(std::size_t size, std::align_val_t al, const void* caller) {
  count_allocation(size, caller);
  void* p = __libc_memalign(static_cast<std::size_t>(al), size == 0 ? 1 : size);
  if (p == nullptr) throw std::bad_alloc();
  return p;
}
}  // namespace

void* operator new(std::size_t size) { return new_or_throw(size, __builtin_return_address(0)); }
void* operator new[](std::size_t size) { return new_or_throw(size, __builtin_return_address(0)); }
void* operator new(std::size_t size, const std::nothrow_t&) noexcept {
  count_allocation(size, __builtin_return_address(0));
  return __libc_malloc(size == 0 ? 1 : size);
}
void* operator new[](std::size_t size, const std::nothrow_t&) noexcept {
  count_allocation(size, __builtin_return_address(0));
  return __libc_malloc(size == 0 ? 1 : size);
}
void* operator new(std::size_t size, std::align_val_t al) {
  return aligned_new_or_throw(size, al, __builtin_return_address(0));
}
void* operator new[](std::size_t size, std::align_val_t al) {
  return aligned_new_or_throw(size, al, __builtin_return_address(0));
}
