#include "satyrr/robot/safety/safety_state.hpp"

namespace satyrr::robot::safety {

const char* to_string(SafetyState s) noexcept {
  switch (s) {
    case SafetyState::kIdle:
      return "IDLE";
    case SafetyState::kBalancing:
      return "BALANCING";
    case SafetyState::kTeleoperated:
      return "TELEOPERATED";
    case SafetyState::kDegraded:
      return "DEGRADED";
    case SafetyState::kSafeStop:
      return "SAFE_STOP";
    case SafetyState::kFallen:
      return "FALLEN";
    case SafetyState::kFaulted:
      return "FAULTED";
    case SafetyState::kEstopped:
      return "ESTOPPED";
  }
  return "UNKNOWN";
}

const char* to_string(SafetyReason r) noexcept {
  switch (r) {
    case SafetyReason::kNone:
      return "none";
    case SafetyReason::kStartup:
      return "startup";
    case SafetyReason::kControllerReady:
      return "controller ready";
    case SafetyReason::kControllerLost:
      return "controller lost";
    case SafetyReason::kArmed:
      return "armed";
    case SafetyReason::kCommandStale:
      return "command stale";
    case SafetyReason::kCommandNonFinite:
      return "command non-finite";
    case SafetyReason::kCommandOutOfRange:
      return "command out of range";
    case SafetyReason::kSessionEnded:
      return "session ended";
    case SafetyReason::kSessionTimedOut:
      return "session timed out";
    case SafetyReason::kForeignSession:
      return "foreign session";
    case SafetyReason::kLinkLossHigh:
      return "link loss high";
    case SafetyReason::kLatencyHigh:
      return "latency high";
    case SafetyReason::kLinkRecovered:
      return "link recovered";
    case SafetyReason::kEstopHmi:
      return "e-stop (HMI)";
    case SafetyReason::kEstopLocal:
      return "e-stop (local)";
    case SafetyReason::kEstopRestored:
      return "e-stop restored from latch store";
    case SafetyReason::kLatchStoreCorrupt:
      return "e-stop latch store corrupt";
    case SafetyReason::kEstopReset:
      return "e-stop reset";
    case SafetyReason::kFallDetected:
      return "fall detected";
    case SafetyReason::kFallCleared:
      return "fall cleared";
    case SafetyReason::kMotorSilent:
      return "motor silent";
    case SafetyReason::kImuStale:
      return "IMU stale";
    case SafetyReason::kCanBusOff:
      return "CAN bus-off";
    case SafetyReason::kTorqueLimitHeld:
      return "torque limit held";
    case SafetyReason::kSpeedLimitHeld:
      return "speed limit held";
    case SafetyReason::kFaultCleared:
      return "fault cleared";
    case SafetyReason::kNoCommand:
      return "no command";
    case SafetyReason::kNotArmed:
      return "not armed";
    case SafetyReason::kNoCompatibleHmi:
      return "no compatible HMI";
    case SafetyReason::kOperatorCheckinLost:
      return "operator check-in lost";
    case SafetyReason::kLatchStoreMissing:
      return "e-stop latch file missing";
    case SafetyReason::kLatchSaveFailed:
      return "e-stop latch cannot be saved";
    case SafetyReason::kUncleanExit:
      return "unclean exit";
    case SafetyReason::kOperatorEnable:
      return "operator enable";
    case SafetyReason::kNotEnabled:
      return "not enabled";
  }
  return "unknown";
}

const char* to_string(MotorMode m) noexcept {
  switch (m) {
    case MotorMode::kDamped:
      return "damped";
    case MotorMode::kBalancing:
      return "balancing";
  }
  return "unknown";
}

}  // namespace satyrr::robot::safety
