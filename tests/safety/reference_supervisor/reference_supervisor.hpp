#pragma once
// FROZEN REFERENCE, tests only: the safety supervisor as it was before issue 24 item 4 (main
// 696fb76, robot_agent/safety/include/satyrr/robot/safety/safety_supervisor.hpp and src/), in
// its own namespace, linked by no agent. The lock-step test (supervisor_lockstep_test.cpp) runs
// it beside today's satyrr::robot::safety::SafetySupervisor on the same inputs and requires
// every output to be equal. Do not edit (only the namespace, the include paths and the start
// helper's name, reference_supervisor_start, differ; command_check.cpp and command_origin() are
// copied too, so nothing of the new code decides here).
// The robot's safety supervisor: one state machine stepped once per 833 Hz loop step.
//
//   IDLE --ready & standstill (& operator enable, balance_start: operator_enable)--> BALANCING
//   BALANCING --fresh own command, near zero, operator checked in, arm--> TELEOPERATED
//   TELEOPERATED <--loss above, or latency above for its hold / both below for hold--> DEGRADED
//   (speed capped) TELEOPERATED|DEGRADED --stale, session ended, bad value, check-in lost-->
//   SAFE_STOP (ramp to 0, balancing) SAFE_STOP --standstill & fresh own command, near zero, arm-->
//   TELEOPERATED any --fault--> FAULTED (damped) --clear for hold--> IDLE any --fall--> FALLEN
//   (damped) --upright for hold--> IDLE any --e-stop latch--> ESTOPPED (controlled stop, lower,
//   then damped) --every latch reset--> BALANCING|IDLE
// Full table with thresholds: robot_agent/safety/SAFETY.md.
//
// Pure: time comes in as SafetyInput::now_mono_ns; step() does no allocation, lock, I/O,
// log or throw. The e-stop latch is persisted by the caller outside the loop whenever
// SafetyOutput::latch_version changes (see EstopLatchSaver).
#include <cstdint>

#include "satyrr/robot/safety/estop_latch.hpp"
#include "satyrr/robot/safety/safety_config.hpp"
#include "satyrr/robot/safety/safety_io.hpp"
#include "satyrr/robot/safety/safety_state.hpp"
#include "satyrr/robot/safety/supervisor_start.hpp"

namespace satyrr::robot::safety_reference {

using namespace satyrr::robot::safety;  // the supervisor's contract: config, input, output

// The copy of control_binding.hpp's command origin as it was (today: authority_rule.hpp).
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

class SafetySupervisor {
 public:
  // `restored`: the latch loaded from the EstopLatchStore at setup. When latched, the
  // supervisor starts in ESTOPPED (kEstopRestored), motors damped. `store_corrupt`: the
  // store could not be read; the supervisor starts latched by both authorities
  // (kLatchStoreCorrupt) and reports a latch change so the store is rewritten.
  // Throws std::invalid_argument when cfg.validate() does.
  explicit SafetySupervisor(const SafetyConfig& cfg, EstopLatch restored = {},
                            bool store_corrupt = false);
  // The robot agent's start (supervisor_start(): latch store, run marker). Latched: starts
  // ESTOPPED with start.reason, motors damped.
  SafetySupervisor(const SafetyConfig& cfg, const SupervisorStart& start);

  void step(const SafetyInput& in, SafetyOutput& out) noexcept;

  SafetyState state() const noexcept { return state_; }
  SafetyReason reason() const noexcept { return reason_; }
  const SafetyConfig& config() const noexcept { return cfg_; }

 private:
  struct CommandView;
  void update_latch(const SafetyInput& in) noexcept;
  void update_latency(const SafetyInput& in) noexcept;
  void update_control(const SafetyInput& in, CommandView& v) noexcept;
  CommandOrigin origin_of(const CommandInput& c) const noexcept;
  void count_foreign_writer(const CommandView& v, const CommandInput& c) noexcept;
  SafetyReason device_fault(const SafetyInput& in, std::uint32_t& flags) noexcept;
  bool link_bad(const LinkInput& l, SafetyReason& why) const noexcept;
  bool link_good(const LinkInput& l) const noexcept;
  bool arm_possible(const SafetyInput& in, const CommandView& v) const noexcept;
  bool arm_triggered(const SafetyInput& in, const CommandView& v, bool possible) noexcept;
  // E-stop check-in (OperatorControl of the command's / controlling session).
  void update_checkin(const SafetyInput& in) noexcept;
  bool checked_in(std::int64_t now_ns) const noexcept;
  // IDLE -> BALANCING allowed this step (balance_start; refused enables counted).
  bool balance_start_allowed(const SafetyInput& in, bool can_balance) noexcept;
  bool store_refuses_arming(const SafetyInput& in) const noexcept;
  void enter(SafetyState s, SafetyReason why, std::int64_t now_ns) noexcept;
  void fill_output(const SafetyInput& in, const CommandView& v, std::uint32_t flags,
                   SafetyOutput& out) const noexcept;

  SafetyConfig cfg_;
  SafetyState state_ = SafetyState::kIdle;
  SafetyReason reason_ = SafetyReason::kStartup;
  bool active_ = false;    // motors balancing (ESTOPPED: still in its controlled stop)
  bool lowering_ = false;  // ESTOPPED: stopped, lowering the body before damping

  EstopLatch latch_;
  std::uint64_t latch_version_ = 0;
  std::uint64_t saved_step_version_ = 0;  // latch_version_ at the end of the last step
  bool prev_hmi_reset_ = true;  // "held" until seen low: a reset held at start does not act
  bool prev_local_reset_ = true;
  std::int64_t estop_entered_ns_ = 0;

  std::uint64_t controller_session_ = 0;
  WriterId controller_writer_;  // the arming command's writer (control_binding.hpp)
  std::int64_t controller_last_rx_ns_ = 0;
  bool session_ended_event_ = false;
  bool session_timeout_event_ = false;

  std::uint64_t arm_session_ = 0;
  bool last_arm_level_ = true;  // unknown counts as held: an edge needs a low first
  std::int64_t arm_hold_since_ns_ = -1;

  std::int64_t torque_sat_since_ns_ = -1;
  std::int64_t speed_sat_since_ns_ = -1;
  std::int64_t recover_since_ns_ = -1;
  std::int64_t latency_high_since_ns_ = -1;  // p99 above degrade_latency_p99_ms since (-1: not)
  bool latency_high_held_ = false;           // ... for degrade_latency_hold_s
  std::int64_t clear_since_ns_ = -1;

  std::uint64_t checkin_session_ = 0;  // the session whose check-ins count (0: none)
  std::int64_t checkin_rx_ns_ = -1;    // its newest check-in's arrival (-1: none yet)
  bool enabled_this_step_ = false;     // an operator enable started balancing this step

  std::uint64_t last_foreign_session_ = 0;
  std::uint32_t last_foreign_seq_ = 0;
  std::uint64_t last_invalid_session_ = 0;
  std::uint32_t last_invalid_seq_ = 0;
  bool counted_invalid_ = false;
  bool counted_foreign_ = false;
  std::uint32_t last_foreign_writer_seq_ = 0;
  bool counted_foreign_writer_ = false;
  SafetyCounters counters_;
};

}  // namespace satyrr::robot::safety_reference
