#pragma once
// A condition held over time: the supervisor's one timer type (latency hold, recovery hold,
// arm hold, fault/fall clear hold, torque/speed saturation). Pure, trivially copyable; time is
// the loop's monotonic clock in ns, given by the caller.
#include <cstdint>

namespace satyrr::robot::safety {

inline double elapsed_s(std::int64_t now_ns, std::int64_t since_ns) noexcept {
  return static_cast<double>(now_ns - since_ns) * 1e-9;
}

class HoldTimer {
 public:
  // Starts (or keeps) timing while `cond` holds, restarts when it does not; true once it held
  // for at least hold_s.
  bool held(bool cond, std::int64_t now_ns, double hold_s) noexcept {
    if (!track(cond, now_ns)) return false;
    return elapsed_s(now_ns, since_ns_) >= hold_s;
  }
  // The same, true only once it held strictly longer than hold_s.
  bool held_longer_than(bool cond, std::int64_t now_ns, double hold_s) noexcept {
    if (!track(cond, now_ns)) return false;
    return elapsed_s(now_ns, since_ns_) > hold_s;
  }
  void restart() noexcept { since_ns_ = kNotRunning; }

 private:
  static constexpr std::int64_t kNotRunning = -1;
  bool track(bool cond, std::int64_t now_ns) noexcept {
    if (!cond) {
      since_ns_ = kNotRunning;
      return false;
    }
    if (since_ns_ < 0) since_ns_ = now_ns;
    return true;
  }
  std::int64_t since_ns_ = kNotRunning;
};

}  // namespace satyrr::robot::safety
