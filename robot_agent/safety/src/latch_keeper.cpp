#include "satyrr/robot/safety/latch_keeper.hpp"

namespace satyrr::robot::safety {

void LatchKeeper::update(const EstopInput& e) noexcept {
  const EstopLatch before = latch_;
  if (e.hmi_estop) latch_.hmi = true;
  if (e.local_estop) latch_.local = true;
  const bool hmi_edge = e.hmi_reset && !prev_hmi_reset_;
  const bool local_edge = e.local_reset && !prev_local_reset_;
  prev_hmi_reset_ = e.hmi_reset;
  prev_local_reset_ = e.local_reset;
  if (hmi_edge && latch_.hmi) {
    if (e.hmi_estop)
      ++refused_resets_;
    else
      latch_.hmi = false;
  }
  if (local_edge && latch_.local) {
    if (e.local_estop)
      ++refused_resets_;
    else
      latch_.local = false;
  }
  if (!(latch_ == before)) ++version_;
}

}  // namespace satyrr::robot::safety
