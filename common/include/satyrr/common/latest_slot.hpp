#pragma once
// Lock-free latest-value slot: one writer thread (a DDS listener) publishes the newest
// sample, the loop thread reads the newest one without ever blocking the writer.
//
// A sequence lock over atomic words: the writer makes the version odd, stores the words,
// makes it even; a reader copies the words and retries if the version changed meanwhile.
// The payload is stored as relaxed atomics, so there is no data race in the C++ sense.
// write_count() lets the reader tell how many samples were overwritten before it looked
// ("superseded"), which is not loss.
#include <array>
#include <atomic>
#include <cstdint>
#include <cstring>
#include <type_traits>

namespace satyrr {

template <typename T>
class LatestSlot {
  static_assert(std::is_trivially_copyable_v<T>, "LatestSlot needs a trivially copyable type");
  static constexpr std::size_t kWords = (sizeof(T) + sizeof(std::uint64_t) - 1) / sizeof(std::uint64_t);

 public:
  LatestSlot() {
    for (auto& w : words_) w.store(0, std::memory_order_relaxed);
  }

  // Single writer only.
  void write(const T& value) {
    std::array<std::uint64_t, kWords> buf{};
    std::memcpy(buf.data(), &value, sizeof(T));
    const std::uint64_t v = version_.load(std::memory_order_relaxed);
    version_.store(v + 1, std::memory_order_relaxed);
    std::atomic_thread_fence(std::memory_order_release);
    for (std::size_t i = 0; i < kWords; ++i) words_[i].store(buf[i], std::memory_order_relaxed);
    version_.store(v + 2, std::memory_order_release);
  }

  // Copies the newest value into `out`. Returns the number of writes so far (0: never
  // written, `out` untouched). Wait-free for the writer, lock-free for the reader.
  std::uint64_t read(T& out) const {
    std::array<std::uint64_t, kWords> buf{};
    for (;;) {
      const std::uint64_t v1 = version_.load(std::memory_order_acquire);
      if (v1 == 0) return 0;
      if (v1 & 1U) continue;
      for (std::size_t i = 0; i < kWords; ++i) buf[i] = words_[i].load(std::memory_order_relaxed);
      std::atomic_thread_fence(std::memory_order_acquire);
      const std::uint64_t v2 = version_.load(std::memory_order_relaxed);
      if (v1 == v2) {
        std::memcpy(static_cast<void*>(&out), buf.data(), sizeof(T));
        return v1 / 2;
      }
    }
  }

  std::uint64_t write_count() const { return version_.load(std::memory_order_acquire) / 2; }

 private:
  std::atomic<std::uint64_t> version_{0};
  std::array<std::atomic<std::uint64_t>, kWords> words_;
};

}  // namespace satyrr
