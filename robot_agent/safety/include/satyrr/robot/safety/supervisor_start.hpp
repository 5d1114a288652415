#pragma once
// How the safety supervisor starts: the latch it restores and, when that is latched, the
// reason it gives for starting ESTOPPED. Made at the robot agent's set-up from the latch
// store and the run marker (supervisor_start() in estop_latch_store.hpp). Plain data.
#include "satyrr/robot/safety/estop_latch.hpp"
#include "satyrr/robot/safety/safety_state.hpp"

namespace satyrr::robot::safety {

struct SupervisorStart {
  EstopLatch latch;                              // latched authorities at start
  SafetyReason reason = SafetyReason::kStartup;  // ESTOPPED's reason when latched
  // The start latch differs from what the store holds: reported as a latch change, so the
  // status thread saves it (a corrupt store rewritten, a missing one created latched).
  bool rewrite_store = false;
};

// From a restored latch alone: corrupt -> both latched (kLatchStoreCorrupt, rewritten);
// latched -> kEstopRestored. (The agent's full rule, with the store policy and the run
// marker, is supervisor_start(LatchLoadResult, ...) in estop_latch_store.hpp.)
SupervisorStart supervisor_start(EstopLatch restored, bool store_corrupt) noexcept;

}  // namespace satyrr::robot::safety
