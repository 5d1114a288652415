#pragma once
// The e-stop latch: which authority latched it. Plain, trivially copyable.
namespace satyrr::robot::safety {

struct EstopLatch {
  bool hmi = false;    // reset only by an explicit HMI reset
  bool local = false;  // reset only by the local reset input
  bool latched() const noexcept { return hmi || local; }
  bool operator==(const EstopLatch&) const = default;
};

}  // namespace satyrr::robot::safety
