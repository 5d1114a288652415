#pragma once
// The verdict over one attack window of the forged-control tests: everything the robot
// published since the window began, judged as "held by the HMI" (TELEOPERATED under the HMI's
// session, not moved, no loop overruns added by the attack). Plain function over the observer's
// records, so its rules are tested without a system (held_window_unit_test).
//
// A host stall (the whole VM, or a higher-priority task, not running the robot's loop thread
// for tens of ms) shows as one jump of many loop overruns between two consecutive states; no
// process of these tests can cause it, since the loop thread runs at SCHED_FIFO 80 above every
// DDS thread and the attacker is SCHED_OTHER. One such jump per window is excused, and so is
// its one consequence the supervisor must draw: when the loop resumes after more than
// command_stale_s (0.1 s) the newest command is stale, so the robot goes SAFE_STOP with reason
// COMMAND_STALE in that step and, the HMI still in control, is re-armed by it. Excused only
// when the departure comes with the stall, the robot returns to TELEOPERATED under the HMI's
// session within kStallRecoveryS, and it did not move; everything after the return is judged
// as usual. Any other departure fails the window.
#include <cstdint>
#include <string>
#include <vector>

#include "satyrr/testing/robot_state_record.hpp"

namespace satyrr::testing {

// Overruns at once that mean a host stall: 25 steps of 1.2 ms, the loop not run for 30 ms.
inline constexpr std::uint32_t kHostStallOverruns = 25;
// A stall's stale departure shows in a RobotState received within this much of the one that
// carries the overrun jump: the same, the next, or (measured: SIGSTOP of the robot for 150 ms)
// the one just before it, 1 ms earlier, the stale step published before its overruns counted.
inline constexpr double kStallDepartureWindowS = 0.05;
// SAFE_STOP from standing, then the HMI's auto-arm (0.3 s after the robot waits for it).
inline constexpr double kStallRecoveryS = 3.0;

struct HeldWindow {
  std::vector<std::string> failures;  // empty: held
  std::string summary;                // "<what>: N loop overruns in M steps[, ...]"
  std::uint32_t stall_overruns = 0;   // the excused jump, 0 if none
  bool stall_departure_excused = false;
  // The only failure is the loop overruns beyond the attack's budget (state and motion held):
  // the caller may tell a loaded host from the attack with a quiet window (below).
  bool only_overruns_over_budget = false;
  std::size_t steps = 0;  // RobotStates in the window
  // Every change of state, reason or controller in the window, and the stall's record:
  // "t 4.885 SAFE_STOP/5 ctl 1a2b", one per line (printed with a failure).
  std::string transitions;
};

// `attack`: the window is an attack's (its loop overruns are judged; after an attack only the
// state and the motion are). `hmi_session`: the controlling session that must keep control.
// A window of an attack that failed only on overruns, judged beside a quiet window of as many
// steps taken right after it (no attack, the same pair): when the quiet window is over the
// same budget too, the host was loaded (other real-time loops, a busy VM), not attacked; the
// attack's overruns are then excused. A quiet window within the budget keeps the failure.
bool loaded_host_explains(const HeldWindow& attack, const HeldWindow& quiet) noexcept;

HeldWindow judge_held_window(const std::vector<RobotStateRecord>& rs, std::uint64_t hmi_session,
                             bool attack, const std::string& what);

}  // namespace satyrr::testing
