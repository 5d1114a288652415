#pragma once
// Who may do what with the HMI e-stop latch (issue 14, authority without DDS Security): the
// loop's side of OperatorControl, after the edge's OperatorIntake. Pure, stepped once per loop
// step with the time given; fills the HMI part of the supervisor's EstopInput.
//
//   e-stop:  any assertion (any HMI writer) latches; the session whose assertion sets the
//            clear HMI latch (clear -> set) becomes the latch's owner. An assertion of a latch
//            already set takes no owner: a latch restored from the latch file or set by a
//            corrupt store has none (unknown) until it is cleared, whoever asserts it again
//   reset:   an explicit reset request (OperatorIntake: never a writer's first sample) resets
//            the HMI latch only when it comes from the owner (same session, same participant);
//            once the owner is gone (silent for owner_silence_s, or it announced its end, or
//            unknown) only the local reset at the robot does, or, with DDS Security on (every
//            HMI writer is then an authenticated HMI identity), any HMI's explicit reset. So
//            without DDS Security a restored latch clears only by the local reset.
//            Other requests while latched are refused and counted. The local reset stands in
//            for the HMI reset of a latch whose owner is gone (it resets the local latch as
//            before, and then the orphaned HMI latch too).
//   session_ended: only the controlling session's own (the edge passes no other).
//   hmi_estop (the cause, for the supervisor's "reset refused while the cause persists"):
//            a new assertion this step, or the controlling session's newest sample set (only
//            while that session still holds control).
#include <cstdint>

#include "satyrr/common/writer_id.hpp"
#include "satyrr/robot/safety/authority_rule.hpp"
#include "satyrr/robot/safety/control_binding.hpp"
#include "satyrr/robot/safety/estop_latch.hpp"
#include "satyrr/robot/safety/safety_io.hpp"

namespace satyrr::robot::safety {

// Trivially copyable (it travels through LatestSlot).
struct OperatorNote {
  std::uint64_t session_id = 0;
  WriterId writer;
  bool estop = false;
  bool session_ended = false;
  std::int64_t rx_mono_ns = 0;
};

struct OperatorAuthorityInput {
  std::int64_t now_mono_ns = 0;
  bool controller_present = false;  // a sample of the controlling session's participant arrived
  OperatorNote controller;          // its newest
  std::uint64_t assertions = 0;     // e-stop assertions the edge saw (a count: a change is new)
  OperatorNote assertion;           // the newest of them
  std::uint64_t resets = 0;         // explicit reset requests the edge saw (a count)
  OperatorNote reset;               // the newest of them
  bool authenticated_hmis =
      false;                 // DDS Security on: every HMI writer is an authenticated identity
  bool local_reset = false;  // the local reset input this step (at the robot)
  EstopLatch latch;          // the supervisor's latch after the previous step
  ControlBinding control;    // ... and its control binding: the controller's sample counts
                             // only while its session still holds control (a dead HMI's
                             // last sample stays in the slot)
};

class OperatorAuthority {
 public:
  // An owner that sent nothing (its e-stop heartbeats, >= 2 Hz while e-stopped) for this long
  // is gone. Twice the HMI's slowest re-publication period.
  static constexpr double kOwnerSilenceS = 1.0;

  // Fills e.hmi_estop, e.hmi_reset (one step per accepted request) and e.ended_session_id.
  void update(const OperatorAuthorityInput& in, EstopInput& e) noexcept;

  bool owner_known() const noexcept { return owner_known_; }
  const OperatorNote& owner() const noexcept { return owner_; }
  bool owner_gone(std::int64_t now_mono_ns) const noexcept;
  std::uint64_t refused_resets() const noexcept { return refused_resets_; }

 private:
  bool is_owner(const OperatorNote& n) const noexcept {
    return owner_known_ && same_operator(n.session_id, n.writer, owner_.session_id, owner_.writer);
  }

  std::uint64_t seen_assertions_ = 0;
  std::uint64_t seen_resets_ = 0;
  bool owner_known_ = false;
  OperatorNote owner_;
  std::int64_t owner_last_mono_ns_ = 0;
  bool owner_ended_ = false;
  std::uint64_t refused_resets_ = 0;
  bool prev_local_reset_ = true;  // as the supervisor: a reset held at start does not act
};

}  // namespace satyrr::robot::safety
