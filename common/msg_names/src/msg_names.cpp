#include "satyrr/msg_names/msg_names.hpp"

#include <satyrr_msgs/RobotState.h>

namespace satyrr::msg_names {
namespace msg = satyrr::wire;

const char* safety_state_name(std::uint32_t s) noexcept {
  switch (s) {
    case msg::SAFETY_STATE_IDLE:
      return "IDLE";
    case msg::SAFETY_STATE_BALANCING:
      return "BALANCING";
    case msg::SAFETY_STATE_TELEOPERATED:
      return "TELEOPERATED";
    case msg::SAFETY_STATE_DEGRADED:
      return "DEGRADED";
    case msg::SAFETY_STATE_SAFE_STOP:
      return "SAFE_STOP";
    case msg::SAFETY_STATE_FALLEN:
      return "FALLEN";
    case msg::SAFETY_STATE_FAULTED:
      return "FAULTED";
    case msg::SAFETY_STATE_ESTOPPED:
      return "ESTOPPED";
  }
  return "UNKNOWN";
}

const char* safety_reason_name(std::uint32_t r) noexcept {
  switch (r) {
    case msg::SAFETY_REASON_NONE:
      return "none";
    case msg::SAFETY_REASON_STARTUP:
      return "startup";
    case msg::SAFETY_REASON_CONTROLLER_READY:
      return "controller ready";
    case msg::SAFETY_REASON_CONTROLLER_LOST:
      return "controller lost";
    case msg::SAFETY_REASON_ARMED:
      return "armed";
    case msg::SAFETY_REASON_COMMAND_STALE:
      return "command stale";
    case msg::SAFETY_REASON_COMMAND_NON_FINITE:
      return "command non-finite";
    case msg::SAFETY_REASON_COMMAND_OUT_OF_RANGE:
      return "command out of range";
    case msg::SAFETY_REASON_SESSION_ENDED:
      return "session ended";
    case msg::SAFETY_REASON_SESSION_TIMED_OUT:
      return "session timed out";
    case msg::SAFETY_REASON_FOREIGN_SESSION:
      return "foreign session";
    case msg::SAFETY_REASON_LINK_LOSS_HIGH:
      return "link loss high";
    case msg::SAFETY_REASON_LATENCY_HIGH:
      return "latency high";
    case msg::SAFETY_REASON_LINK_RECOVERED:
      return "link recovered";
    case msg::SAFETY_REASON_ESTOP_HMI:
      return "e-stop (HMI)";
    case msg::SAFETY_REASON_ESTOP_LOCAL:
      return "e-stop (local)";
    case msg::SAFETY_REASON_ESTOP_RESTORED:
      return "e-stop restored from latch store";
    case msg::SAFETY_REASON_LATCH_STORE_CORRUPT:
      return "e-stop latch store corrupt";
    case msg::SAFETY_REASON_ESTOP_RESET:
      return "e-stop reset";
    case msg::SAFETY_REASON_FALL_DETECTED:
      return "fall detected";
    case msg::SAFETY_REASON_FALL_CLEARED:
      return "fall cleared";
    case msg::SAFETY_REASON_MOTOR_SILENT:
      return "motor silent";
    case msg::SAFETY_REASON_IMU_STALE:
      return "IMU stale";
    case msg::SAFETY_REASON_CAN_BUS_OFF:
      return "CAN bus-off";
    case msg::SAFETY_REASON_TORQUE_LIMIT_HELD:
      return "torque limit held";
    case msg::SAFETY_REASON_SPEED_LIMIT_HELD:
      return "speed limit held";
    case msg::SAFETY_REASON_FAULT_CLEARED:
      return "fault cleared";
    case msg::SAFETY_REASON_NO_COMMAND:
      return "no command";
    case msg::SAFETY_REASON_NOT_ARMED:
      return "not armed";
    case msg::SAFETY_REASON_NO_COMPATIBLE_HMI:
      return "no compatible HMI";
    case msg::SAFETY_REASON_OPERATOR_CHECKIN_LOST:
      return "operator check-in lost";
    case msg::SAFETY_REASON_LATCH_STORE_MISSING:
      return "e-stop latch file missing";
    case msg::SAFETY_REASON_LATCH_SAVE_FAILED:
      return "e-stop latch cannot be saved";
    case msg::SAFETY_REASON_UNCLEAN_EXIT:
      return "unclean exit";
    case msg::SAFETY_REASON_OPERATOR_ENABLE:
      return "operator enable";
    case msg::SAFETY_REASON_NOT_ENABLED:
      return "not enabled";
  }
  return "unknown";
}

namespace {
constexpr const char* kMotorNames[4] = {"hip_left", "hip_right", "wheel_left", "wheel_right"};
constexpr unsigned kMotorCodeBits = msg::DEVICE_FAULT_MOTOR_CODE_BITS;
}  // namespace

std::string device_fault_bit_name(unsigned bit) {
  const std::uint32_t flag = bit < 32 ? 1u << bit : 0u;
  switch (flag) {
    case msg::DEVICE_FAULT_IMU_STALE:
      return "IMU stale";
    case msg::DEVICE_FAULT_CAN_BUS_OFF:
      return "CAN bus-off (supervisor)";
    case msg::DEVICE_FAULT_TORQUE_LIMIT_HELD:
      return "torque limit held";
    case msg::DEVICE_FAULT_SPEED_LIMIT_HELD:
      return "speed limit held";
    case msg::DEVICE_FAULT_FALLEN:
      return "fallen";
    default:
      break;
  }
  const unsigned motor_lo = msg::DEVICE_FAULT_MOTOR_SHIFT;
  if (bit >= motor_lo && bit < motor_lo + 4 * kMotorCodeBits) {
    const unsigned motor = (bit - motor_lo) / kMotorCodeBits;
    const std::uint32_t code = 1u << ((bit - motor_lo) % kMotorCodeBits);
    const std::string name = kMotorNames[motor];
    if (code == msg::DEVICE_FAULT_MOTOR_NO_REPLY) return name + " no reply";
    if (code == msg::DEVICE_FAULT_MOTOR_NOT_ENABLED) return name + " not enabled";
    if (code == msg::DEVICE_FAULT_MOTOR_BAD_REPLY) return name + " bad reply";
    return name + " reserved bit " + std::to_string(bit);
  }
  const unsigned bus_lo = msg::DEVICE_FAULT_BUS_SHIFT;
  if (bit >= bus_lo && bit < bus_lo + 4) {
    const std::uint32_t code = 1u << (bit - bus_lo);
    if (code == msg::DEVICE_FAULT_BUS_ERROR_PASSIVE) return "CAN error passive";
    if (code == msg::DEVICE_FAULT_BUS_OFF) return "CAN bus-off";
    if (code == msg::DEVICE_FAULT_BUS_TX_FAILED) return "CAN tx failed";
  }
  const unsigned imu_lo = msg::DEVICE_FAULT_IMU_SHIFT;
  if (bit >= imu_lo && bit < imu_lo + 4) {
    const std::uint32_t code = 1u << (bit - imu_lo);
    if (code == msg::DEVICE_FAULT_IMU_DEVICE_DEGRADED) return "IMU device degraded";
    if (code == msg::DEVICE_FAULT_IMU_DEVICE_FAULT) return "IMU device fault";
  }
  return "reserved bit " + std::to_string(bit);
}

std::string device_fault_names(std::uint32_t flags) {
  if (flags == 0) return "none";
  std::string out;
  for (unsigned bit = 0; bit < 32; ++bit) {
    if ((flags & (1u << bit)) == 0) continue;
    if (!out.empty()) out += ", ";
    out += device_fault_bit_name(bit);
  }
  return out;
}

}  // namespace satyrr::msg_names
