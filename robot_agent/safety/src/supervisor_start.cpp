#include "satyrr/robot/safety/supervisor_start.hpp"

namespace satyrr::robot::safety {

SupervisorStart supervisor_start(EstopLatch restored, bool store_corrupt) noexcept {
  SupervisorStart s;
  if (store_corrupt) {
    s.latch = EstopLatch{true, true};
    s.reason = SafetyReason::kLatchStoreCorrupt;
    s.rewrite_store = true;
  } else {
    s.latch = restored;
    if (restored.latched()) s.reason = SafetyReason::kEstopRestored;
  }
  return s;
}

SupervisorStart supervisor_start(StoredLatchStatus status, EstopLatch stored,
                                 bool latch_store_required, bool unclean_exit) noexcept {
  SupervisorStart s;
  if (status == StoredLatchStatus::kCorrupt) {
    s.latch = EstopLatch{true, true};
    s.reason = SafetyReason::kLatchStoreCorrupt;
    s.rewrite_store = true;
    return s;
  }
  if (status == StoredLatchStatus::kMissing && latch_store_required) {
    s.latch = EstopLatch{false, true};
    s.reason = SafetyReason::kLatchStoreMissing;
    s.rewrite_store = true;
    return s;
  }
  s.latch = status == StoredLatchStatus::kOk ? stored : EstopLatch{};
  if (unclean_exit) {
    s.rewrite_store = !s.latch.local;
    s.latch.local = true;
    s.reason = SafetyReason::kUncleanExit;
    return s;
  }
  if (s.latch.latched()) s.reason = SafetyReason::kEstopRestored;
  return s;
}

}  // namespace satyrr::robot::safety
