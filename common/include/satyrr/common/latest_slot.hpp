#pragma once
// Lock-free latest-value slot: one writer thread (a DDS listener) publishes the newest
// sample, any number of reader threads (the loop, a status thread) copy the newest one
// without ever blocking the writer, and without ever waiting for it.
//
// A ring of kCopies copies under two counters: write n stores copy n % kCopies, announcing
// it first (begun_ = n) and publishing it after (seq_ = n). A reader copies the newest
// published copy and keeps it unless the writer has meanwhile begun the write that reuses
// that copy, kCopies writes later. So a writer preempted (or frozen) in the middle of a
// write costs a reader nothing: it reads the previous, complete sample from another copy
// at once. A reader retries only when the writer completed kCopies - 1 whole writes and
// began one more during the reader's copy (only while the writer makes fast progress and
// the reader is preempted mid-copy), and gives up after kReadAttempts copies (returns 0:
// "no new sample this time", `out` untouched), so read() is bounded whatever the
// scheduling. The payload is stored as relaxed atomics, so there is no data race in the
// C++ sense.
//
// write_count() lets the reader tell how many samples were overwritten before it looked
// ("superseded"), which is not loss.
//
// Probe: a test hook (two static functions, see NoSlotProbe) that tests use to freeze a
// writer in the middle of a write or to race a reader deterministically; empty otherwise.
#include <array>
#include <atomic>
#include <cstdint>
#include <cstring>
#include <type_traits>

namespace satyrr {

struct NoSlotProbe {
  static void writer_mid_copy(int /*copy*/) noexcept {}  // the writer has stored half of a copy
  static void reader_copied() noexcept {}  // a reader copied the words, not yet checked
};

template <typename T, typename Probe = NoSlotProbe>
class LatestSlot {
  static_assert(std::is_trivially_copyable_v<T>, "LatestSlot needs a trivially copyable type");
  static constexpr std::size_t kWords =
      (sizeof(T) + sizeof(std::uint64_t) - 1) / sizeof(std::uint64_t);
  using Words = std::array<std::atomic<std::uint64_t>, kWords>;

 public:
  static constexpr std::uint64_t kCopies = 4;
  // A reader copies at most this many times before it reports "no new sample".
  static constexpr int kReadAttempts = 4;

  LatestSlot() {
    for (auto& copy : copies_) {
      for (auto& w : copy) w.store(0, std::memory_order_relaxed);
    }
  }

  // Single writer only. Wait-free: one copy stored, no loop.
  void write(const T& value) noexcept {
    std::array<std::uint64_t, kWords> buf{};
    std::memcpy(buf.data(), &value, sizeof(T));
    const std::uint64_t n = seq_.load(std::memory_order_relaxed) + 1;
    // Announce write n before touching its copy; the fence keeps the announcement ahead of
    // the stores for any reader that sees one of them.
    begun_.store(n, std::memory_order_relaxed);
    std::atomic_thread_fence(std::memory_order_release);
    Words& copy = copies_[n % kCopies];
    constexpr std::size_t kHalf = kWords / 2;
    for (std::size_t i = 0; i < kHalf; ++i) copy[i].store(buf[i], std::memory_order_relaxed);
    Probe::writer_mid_copy(static_cast<int>(n % kCopies));
    for (std::size_t i = kHalf; i < kWords; ++i) copy[i].store(buf[i], std::memory_order_relaxed);
    seq_.store(n, std::memory_order_release);  // publish
  }

  // Copies the newest complete value into `out` and returns the number of writes it
  // reflects (write n is the n-th call of write()). Returns 0 with `out` untouched when
  // nothing was written yet, or when the writer overtook each of kReadAttempts copies:
  // the caller treats it as "no new sample" this time.
  std::uint64_t read(T& out) const noexcept {
    std::array<std::uint64_t, kWords> buf{};
    for (int attempt = 0; attempt < kReadAttempts; ++attempt) {
      const std::uint64_t n = seq_.load(std::memory_order_acquire);
      if (n == 0) return 0;
      const Words& copy = copies_[n % kCopies];
      for (std::size_t i = 0; i < kWords; ++i) buf[i] = copy[i].load(std::memory_order_relaxed);
      Probe::reader_copied();
      std::atomic_thread_fence(std::memory_order_acquire);
      // Intact unless write n + kCopies, which reuses this copy, has begun meanwhile.
      if (begun_.load(std::memory_order_relaxed) < n + kCopies) {
        std::memcpy(static_cast<void*>(&out), buf.data(), sizeof(T));
        return n;
      }
    }
    return 0;
  }

  // Writes completed so far (a write under way is not counted).
  std::uint64_t write_count() const noexcept { return seq_.load(std::memory_order_acquire); }

 private:
  std::atomic<std::uint64_t> seq_{0};    // writes completed (published)
  std::atomic<std::uint64_t> begun_{0};  // writes begun
  std::array<Words, kCopies> copies_;
};

}  // namespace satyrr
