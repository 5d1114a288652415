#pragma once
// The supervisor's states, the reason for every transition, and the motor modes.
//
// SafetyState maps 1:1 onto RobotState's SAFETY_STATE_* constants (same numeric values,
// static_asserts in safety_wire.cpp): the agent publishes the value as the uint32
// RobotState.safety_state. SafetyReason
// goes out as RobotState.safety_reason (uint32): its numeric values are part of the wire
// contract with the HMI, so new reasons are appended, never renumbered.
#include <cstdint>

namespace satyrr::robot::safety {

enum class SafetyState : std::uint8_t {
  kIdle = 0,          // controller not up: motors damped
  kBalancing = 1,     // balancing in place, reference held at zero, not armed
  kTeleoperated = 2,  // armed: the controlling session's commands drive the robot
  kDegraded = 3,      // armed, link poor: commands drive with a reduced speed cap
  kSafeStop = 4,      // commands unusable: reference ramps to zero, still balancing
  kFallen = 5,        // fall detected: motors damped
  kFaulted = 6,       // device or controller fault: motors damped
  kEstopped = 7,      // e-stop latched: controlled stop, then damped
};

enum class SafetyReason : std::uint32_t {
  kNone = 0,
  kStartup = 1,             // initial state after construction
  kControllerReady = 2,     // IDLE -> BALANCING
  kControllerLost = 3,      // balance controller stopped reporting ready while active
  kArmed = 4,               // BALANCING/SAFE_STOP -> TELEOPERATED (or DEGRADED)
  kCommandStale = 5,        // controlling session's newest command older than the deadline
  kCommandNonFinite = 6,    // NaN or +-Inf in a command value
  kCommandOutOfRange = 7,   // a command value beyond its configured absolute limit
  kSessionEnded = 8,        // controlling session announced its end
  kSessionTimedOut = 9,     // controlling session silent longer than session_timeout_s
  kForeignSession = 10,     // command from a session that does not hold control (rejected)
  kLinkLossHigh = 11,       // window loss above the degrade threshold
  kLatencyHigh = 12,        // p99 latency above the degrade threshold
  kLinkRecovered = 13,      // DEGRADED -> TELEOPERATED after the recovery hold
  kEstopHmi = 14,           // HMI e-stop latched
  kEstopLocal = 15,         // local e-stop input latched
  kEstopRestored = 16,      // latch loaded as set from the store at start-up
  kLatchStoreCorrupt = 17,  // latch file unreadable/corrupt: treated as latched (both)
  kEstopReset = 18,         // every latch reset: ESTOPPED -> BALANCING or IDLE
  kFallDetected = 19,
  kFallCleared = 20,  // FALLEN -> IDLE after upright_hold_s
  kMotorSilent = 21,
  kImuStale = 22,
  kCanBusOff = 23,
  kTorqueLimitHeld = 24,
  kSpeedLimitHeld = 25,
  kFaultCleared = 26,         // FAULTED -> IDLE after fault_clear_hold_s
  kNoCommand = 27,            // command status only: nothing received from the session
  kNotArmed = 28,             // command status only: fresh command, but the robot is not armed
  kNoCompatibleHmi = 29,      // command status only: the only HMIs seen (hello) speak another
                              // protocol major; arming is refused
  kOperatorCheckinLost = 30,  // TELEOPERATED/DEGRADED -> SAFE_STOP: no OperatorControl of the
                              // controlling session for operator_checkin_timeout_s; as command
                              // status: arming refused, the arming session has not checked in
  kLatchStoreMissing = 31,    // latch_store_required and no latch file: local latch at start-up
  kLatchSaveFailed = 32,      // command status only: latch_store_required and the latch could
                              // not be saved; arming is refused (a balancing robot keeps balancing)
  kUncleanExit = 33,          // the previous run did not exit cleanly (crash, watchdog, SIGKILL):
                              // local latch at start-up, restart is not re-enable
  kOperatorEnable =
      34,            // IDLE -> BALANCING on the operator's enable (balance_start: operator_enable)
  kNotEnabled = 35,  // command status only: IDLE, balancing waits for the operator's enable
};

// What the motors are told to do. Never "limp": the firmware's own timeout zeroes the
// command and a WIP without torque falls uncontrolled.
enum class MotorMode : std::uint8_t {
  kDamped = 0,     // defined damping command: zero position gain, kd > 0, zero torque
  kBalancing = 1,  // balance controller active
};

const char* to_string(SafetyState s) noexcept;
const char* to_string(SafetyReason r) noexcept;
const char* to_string(MotorMode m) noexcept;

}  // namespace satyrr::robot::safety
