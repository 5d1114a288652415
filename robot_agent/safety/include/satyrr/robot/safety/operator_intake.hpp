#pragma once
// OperatorControl at arrival (the robot's DDS edge, listener thread), per writer: which of a
// sample's flags may act, before anything reaches the loop (issue 14, authority without DDS
// Security). Pure: no DDS types, no clock, no allocation (a fixed table of writers).
//
//   controller       the sample is of the controlling session, from that session's
//                    participant (the writer GUID prefix of the command writer that armed
//                    it): its e-stop flag and its session_ended count (the loop's slot)
//   estop_assertion  the e-stop flag is set: any HMI writer may stop the robot (with DDS
//                    Security on: any HMI identity)
//   reset_request    estop_reset_count differs from this writer's previous sample of the same
//                    session: an explicit reset. A writer's first sample of a session (a new
//                    or restarted HMI) is only the baseline, never a reset; the loop decides
//                    whether the requester may reset (OperatorAuthority)
//   rejected         a session_ended naming the controlling session from another participant
//                    (a forged end): ignored and counted
// Nothing else of a non-controlling participant acts.
#include <array>
#include <cstddef>
#include <cstdint>

#include "satyrr/common/writer_id.hpp"
#include "satyrr/robot/safety/authority_rule.hpp"
#include "satyrr/robot/safety/control_binding.hpp"

namespace satyrr::robot::safety {

struct OperatorArrival {
  std::uint64_t session_id = 0;
  WriterId writer;
  bool estop = false;
  std::uint32_t estop_reset_count = 0;
  bool session_ended = false;
  std::int64_t rx_mono_ns = 0;
};

struct OperatorVerdict {
  bool controller = false;
  bool estop_assertion = false;
  bool reset_request = false;
  bool rejected = false;
};

// Whose flags count: from_controller(), from_control_participant() and link_stats_accepted()
// (authority_rule.hpp, the one rule the edge, OperatorAuthority and the supervisor share).

class OperatorIntake {
 public:
  // Writers remembered; the least recently heard one is forgotten for a new one (its next
  // sample is then a baseline again: a reset is lost, never invented).
  static constexpr std::size_t kWriters = 8;

  OperatorVerdict on_arrival(const OperatorArrival& a, const ControlBinding& control) noexcept;
  std::uint64_t rejected() const noexcept { return rejected_; }

 private:
  struct Entry {
    bool used = false;
    WriterId writer;
    std::uint64_t session_id = 0;
    std::uint32_t reset_count = 0;
    std::int64_t last_rx_mono_ns = 0;
  };
  Entry& entry_for(const WriterId& writer, bool& found) noexcept;

  std::array<Entry, kWriters> table_{};
  std::uint64_t rejected_ = 0;
};

}  // namespace satyrr::robot::safety
