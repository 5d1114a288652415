#pragma once
// Clock reads for the I/O edges. The pure cores never call these: they take stamps as inputs.
#include <cstdint>
#include <ctime>

namespace satyrr {

inline std::int64_t to_ns(const timespec& ts) {
  return static_cast<std::int64_t>(ts.tv_sec) * 1'000'000'000LL + ts.tv_nsec;
}

inline timespec to_timespec(std::int64_t ns) {
  timespec ts{};
  ts.tv_sec = static_cast<time_t>(ns / 1'000'000'000LL);
  ts.tv_nsec = static_cast<long>(ns % 1'000'000'000LL);
  return ts;
}

// CLOCK_MONOTONIC: loop deadlines and ages on one host.
inline std::int64_t mono_now_ns() {
  timespec ts{};
  clock_gettime(CLOCK_MONOTONIC, &ts);
  return to_ns(ts);
}

// CLOCK_REALTIME: stamps that cross hosts (comparable when the hosts are synchronised).
inline std::int64_t realtime_now_ns() {
  timespec ts{};
  clock_gettime(CLOCK_REALTIME, &ts);
  return to_ns(ts);
}

}  // namespace satyrr
