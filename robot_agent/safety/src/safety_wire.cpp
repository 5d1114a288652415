// The supervisor's wire values equal idl/'s (a compile-time check, no code): SafetyState and
// SafetyReason as RobotState carries them, and the device_fault_flags layout.
#include <satyrr_msgs/RobotState.h>

#include <cstdint>
#include <satyrr_msgs/wire.hpp>

#include "satyrr/robot/motor_set.hpp"
#include "satyrr/robot/safety/device_fault_flags.hpp"
#include "satyrr/robot/safety/safety_io.hpp"
#include "satyrr/robot/safety/safety_state.hpp"

namespace satyrr::robot::safety {
namespace {
namespace msg = satyrr::wire;

template <typename A, typename B>
constexpr bool same_value(A a, B b) {
  return static_cast<std::uint32_t>(a) == static_cast<std::uint32_t>(b);
}

static_assert(same_value(SafetyState::kIdle, msg::SAFETY_STATE_IDLE));
static_assert(same_value(SafetyState::kBalancing, msg::SAFETY_STATE_BALANCING));
static_assert(same_value(SafetyState::kTeleoperated, msg::SAFETY_STATE_TELEOPERATED));
static_assert(same_value(SafetyState::kDegraded, msg::SAFETY_STATE_DEGRADED));
static_assert(same_value(SafetyState::kSafeStop, msg::SAFETY_STATE_SAFE_STOP));
static_assert(same_value(SafetyState::kFallen, msg::SAFETY_STATE_FALLEN));
static_assert(same_value(SafetyState::kFaulted, msg::SAFETY_STATE_FAULTED));
static_assert(same_value(SafetyState::kEstopped, msg::SAFETY_STATE_ESTOPPED));
static_assert(same_value(SafetyReason::kNone, msg::SAFETY_REASON_NONE));
static_assert(same_value(SafetyReason::kStartup, msg::SAFETY_REASON_STARTUP));
static_assert(same_value(SafetyReason::kControllerReady, msg::SAFETY_REASON_CONTROLLER_READY));
static_assert(same_value(SafetyReason::kControllerLost, msg::SAFETY_REASON_CONTROLLER_LOST));
static_assert(same_value(SafetyReason::kArmed, msg::SAFETY_REASON_ARMED));
static_assert(same_value(SafetyReason::kCommandStale, msg::SAFETY_REASON_COMMAND_STALE));
static_assert(same_value(SafetyReason::kCommandNonFinite, msg::SAFETY_REASON_COMMAND_NON_FINITE));
static_assert(same_value(SafetyReason::kCommandOutOfRange,
                         msg::SAFETY_REASON_COMMAND_OUT_OF_RANGE));
static_assert(same_value(SafetyReason::kSessionEnded, msg::SAFETY_REASON_SESSION_ENDED));
static_assert(same_value(SafetyReason::kSessionTimedOut, msg::SAFETY_REASON_SESSION_TIMED_OUT));
static_assert(same_value(SafetyReason::kForeignSession, msg::SAFETY_REASON_FOREIGN_SESSION));
static_assert(same_value(SafetyReason::kLinkLossHigh, msg::SAFETY_REASON_LINK_LOSS_HIGH));
static_assert(same_value(SafetyReason::kLatencyHigh, msg::SAFETY_REASON_LATENCY_HIGH));
static_assert(same_value(SafetyReason::kLinkRecovered, msg::SAFETY_REASON_LINK_RECOVERED));
static_assert(same_value(SafetyReason::kEstopHmi, msg::SAFETY_REASON_ESTOP_HMI));
static_assert(same_value(SafetyReason::kEstopLocal, msg::SAFETY_REASON_ESTOP_LOCAL));
static_assert(same_value(SafetyReason::kEstopRestored, msg::SAFETY_REASON_ESTOP_RESTORED));
static_assert(same_value(SafetyReason::kLatchStoreCorrupt, msg::SAFETY_REASON_LATCH_STORE_CORRUPT));
static_assert(same_value(SafetyReason::kEstopReset, msg::SAFETY_REASON_ESTOP_RESET));
static_assert(same_value(SafetyReason::kFallDetected, msg::SAFETY_REASON_FALL_DETECTED));
static_assert(same_value(SafetyReason::kFallCleared, msg::SAFETY_REASON_FALL_CLEARED));
static_assert(same_value(SafetyReason::kMotorSilent, msg::SAFETY_REASON_MOTOR_SILENT));
static_assert(same_value(SafetyReason::kImuStale, msg::SAFETY_REASON_IMU_STALE));
static_assert(same_value(SafetyReason::kCanBusOff, msg::SAFETY_REASON_CAN_BUS_OFF));
static_assert(same_value(SafetyReason::kTorqueLimitHeld, msg::SAFETY_REASON_TORQUE_LIMIT_HELD));
static_assert(same_value(SafetyReason::kSpeedLimitHeld, msg::SAFETY_REASON_SPEED_LIMIT_HELD));
static_assert(same_value(SafetyReason::kFaultCleared, msg::SAFETY_REASON_FAULT_CLEARED));
static_assert(same_value(SafetyReason::kNoCommand, msg::SAFETY_REASON_NO_COMMAND));
static_assert(same_value(SafetyReason::kNotArmed, msg::SAFETY_REASON_NOT_ARMED));
static_assert(same_value(SafetyReason::kNoCompatibleHmi, msg::SAFETY_REASON_NO_COMPATIBLE_HMI));
static_assert(same_value(SafetyReason::kOperatorCheckinLost,
                         msg::SAFETY_REASON_OPERATOR_CHECKIN_LOST));
static_assert(same_value(SafetyReason::kLatchStoreMissing, msg::SAFETY_REASON_LATCH_STORE_MISSING));
static_assert(same_value(SafetyReason::kLatchSaveFailed, msg::SAFETY_REASON_LATCH_SAVE_FAILED));
static_assert(same_value(SafetyReason::kUncleanExit, msg::SAFETY_REASON_UNCLEAN_EXIT));
static_assert(same_value(SafetyReason::kOperatorEnable, msg::SAFETY_REASON_OPERATOR_ENABLE));
static_assert(same_value(SafetyReason::kNotEnabled, msg::SAFETY_REASON_NOT_ENABLED));

static_assert(kFaultImuStale == msg::DEVICE_FAULT_IMU_STALE);
static_assert(kFaultCanBusOff == msg::DEVICE_FAULT_CAN_BUS_OFF);
static_assert(kFaultTorqueLimitHeld == msg::DEVICE_FAULT_TORQUE_LIMIT_HELD);
static_assert(kFaultSpeedLimitHeld == msg::DEVICE_FAULT_SPEED_LIMIT_HELD);
static_assert(kFaultFallen == msg::DEVICE_FAULT_FALLEN);
static_assert(kFaultSupervisorMask == msg::DEVICE_FAULT_SUPERVISOR_MASK);
static_assert(kFaultMotorShift == msg::DEVICE_FAULT_MOTOR_SHIFT);
static_assert(kFaultMotorCodeBits == msg::DEVICE_FAULT_MOTOR_CODE_BITS);
static_assert(kFaultBusShift == msg::DEVICE_FAULT_BUS_SHIFT);
static_assert(kFaultImuShift == msg::DEVICE_FAULT_IMU_SHIFT);
static_assert(kFaultImuDeviceDegraded == msg::DEVICE_FAULT_IMU_DEVICE_DEGRADED);
static_assert(kFaultImuDeviceFault == msg::DEVICE_FAULT_IMU_DEVICE_FAULT);
// The devices' codes travel unchanged in their fields.
static_assert(same_value(kMotorFaultNoReply, msg::DEVICE_FAULT_MOTOR_NO_REPLY));
static_assert(same_value(kMotorFaultNotEnabled, msg::DEVICE_FAULT_MOTOR_NOT_ENABLED));
static_assert(same_value(kMotorFaultBadReply, msg::DEVICE_FAULT_MOTOR_BAD_REPLY));
static_assert(same_value(kBusFaultErrorPassive, msg::DEVICE_FAULT_BUS_ERROR_PASSIVE));
static_assert(same_value(kBusFaultBusOff, msg::DEVICE_FAULT_BUS_OFF));
static_assert(same_value(kBusFaultTxFailed, msg::DEVICE_FAULT_BUS_TX_FAILED));

}  // namespace
}  // namespace satyrr::robot::safety
