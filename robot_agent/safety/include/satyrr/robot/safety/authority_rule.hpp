#pragma once
// The one authority rule (issue 14, authority without DDS Security): who may command, whose
// OperatorControl and LinkStats count, and who may reset the HMI e-stop latch. Shared by the
// robot's DDS edge at arrival (RobotDdsEdge: commands, OperatorIntake, LinkStats), the loop's
// OperatorAuthority and the supervisor (ControlSession), so each judges a sample by the same
// rule. Pure, header-only, no allocation.
//
//   command        the controlling session's, from the writer that armed it (control_binding);
//                  while nobody controls, any session may arm
//   operator       OperatorControl and LinkStats of the controlling session's participant (the
//                  GUID prefix of that writer); while nobody controls, of the participant of the
//                  command stream the link monitor follows
//   e-stop         anyone: any HMI writer may assert it (OperatorIntake)
//   reset          the HMI latch: by its owner (the session whose assertion set the clear
//                  latch, same participant; a latch restored at start has none); once the owner
//                  is gone or unknown, by the robot's local reset, or, with DDS Security on, by
//                  any HMI's explicit reset
#include <cstdint>

#include "satyrr/common/writer_id.hpp"
#include "satyrr/robot/safety/control_binding.hpp"

namespace satyrr::robot::safety {

enum class CommandOrigin : std::uint8_t {
  kFree,            // nobody holds control: any session may arm
  kController,      // the controlling session from its bound writer
  kForeignSession,  // another session while one holds control
  kForeignWriter,   // the controlling session's id from another writer
};

// A binding without a valid writer (a test's plain input) binds the session only.
inline CommandOrigin command_origin(const ControlBinding& b, std::uint64_t session_id,
                                    const WriterId& writer) noexcept {
  if (!b.bound()) return CommandOrigin::kFree;
  if (session_id != b.session_id) return CommandOrigin::kForeignSession;
  if (b.writer.valid() && writer != b.writer) return CommandOrigin::kForeignWriter;
  return CommandOrigin::kController;
}

// The same operator: the same session from the same participant.
inline bool same_operator(std::uint64_t session_a, const WriterId& a, std::uint64_t session_b,
                          const WriterId& b) noexcept {
  return session_a == session_b && a.same_participant(b);
}

// Of the controlling session's participant (a binding without a valid writer checks the
// session only).
inline bool from_controller(const ControlBinding& control, std::uint64_t session_id,
                            const WriterId& writer) noexcept {
  if (!control.bound() || session_id != control.session_id) return false;
  return !control.writer.valid() || writer.same_participant(control.writer);
}

// The participant whose OperatorControl (e-stop flag, session end, enable, check-in) counts:
// the controlling session's; while nobody controls, the participant of the command stream the
// link monitor follows (`stream`: its session and writer).
inline bool from_control_participant(const ControlBinding& control, const ControlBinding& stream,
                                     std::uint64_t session_id, const WriterId& writer) noexcept {
  return from_controller(control.bound() ? control : stream, session_id, writer);
}

// LinkStats (its clock offset sets the one-way latency the supervisor judges): the same
// participant as OperatorControl.
inline bool link_stats_accepted(const ControlBinding& control, const ControlBinding& stream,
                                std::uint64_t session_id, const WriterId& writer) noexcept {
  return from_control_participant(control, stream, session_id, writer);
}

// An explicit HMI reset request resets the HMI latch.
inline bool hmi_reset_allowed(bool by_owner, bool owner_gone, bool authenticated_hmis) noexcept {
  return by_owner || (owner_gone && authenticated_hmis);
}

// The robot's local reset also resets the HMI latch (it stands in for an owner that is gone).
inline bool local_reset_clears_hmi_latch(bool owner_gone) noexcept { return owner_gone; }

}  // namespace satyrr::robot::safety
