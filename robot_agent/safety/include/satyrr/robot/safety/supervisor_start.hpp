#pragma once
// How the safety supervisor starts: the latch it restores and, when that is latched, the
// reason it gives for starting ESTOPPED. Made at the robot agent's set-up from what the latch
// store and the run marker found (satyrr::robot::persistence reads them; this is the rule).
// Plain data, pure.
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

// What the latch store held at start-up (persistence::EstopLatchStore::load()).
enum class StoredLatchStatus {
  kOk,       // file read and valid
  kMissing,  // no file yet (first start): not latched
  kCorrupt,  // unreadable or invalid: the caller must treat it as latched
};

// From a restored latch alone: corrupt -> both latched (kLatchStoreCorrupt, rewritten);
// latched -> kEstopRestored. (The agent's full rule, with the store policy and the run
// marker, is the overload below.)
SupervisorStart supervisor_start(EstopLatch restored, bool store_corrupt) noexcept;

// The robot agent's start from the store's finding, in order:
//   corrupt or unreadable          both latched, kLatchStoreCorrupt, store rewritten
//   missing, `latch_store_required` local latched, kLatchStoreMissing, store written latched
//   `unclean_exit` (run marker)     local latched (added to what was stored), kUncleanExit,
//                                   store rewritten
//   stored latched                 as stored, kEstopRestored
//   otherwise                      unlatched (kStartup); a missing file with
//                                  latch_store_required false is unlatched too
SupervisorStart supervisor_start(StoredLatchStatus status, EstopLatch stored,
                                 bool latch_store_required, bool unclean_exit) noexcept;

}  // namespace satyrr::robot::safety
