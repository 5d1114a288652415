#pragma once
// Device interface: the robot's four actuators (two hips, two wheels).
//
// Backends (chosen by config, never by #ifdef): the plant simulation directly, the plant
// simulation behind simulated Mini Cheetah CAN frames, and real Mini Cheetah motors over
// SocketCAN. All positions and velocities are at the actuator output (after the 6:1
// reduction). Wheel angles are relative to the body, hip angles are theta_1 of the paper
// (between torso and link 1).
#include <array>
#include <cstdint>

namespace satyrr::robot {

enum class Motor : std::uint8_t { kHipLeft = 0, kHipRight = 1, kWheelLeft = 2, kWheelRight = 3 };
inline constexpr std::size_t kMotorCount = 4;
inline constexpr std::size_t index(Motor m) { return static_cast<std::size_t>(m); }

// Mini Cheetah style impedance command: torque = kp (p_des - p) + kd (v_des - v) + t_ff.
struct MotorCommand {
  double position_rad = 0.0;
  double velocity_radps = 0.0;
  double kp_nm_per_rad = 0.0;
  double kd_nm_s_per_rad = 0.0;
  double torque_ff_nm = 0.0;
};

struct MotorReading {
  double position_rad = 0.0;
  double velocity_radps = 0.0;
  double torque_nm = 0.0;
  std::int64_t stamp_mono_ns = 0;  // when the reading was taken (reply arrival)
  bool fresh = false;              // true when this cycle produced a new reply
};

// Per-motor fault bits.
enum MotorFault : std::uint32_t {
  kMotorFaultNone = 0,
  kMotorFaultNoReply = 1U << 0,     // reply deadline missed for too many cycles
  kMotorFaultNotEnabled = 1U << 1,  // not in motor mode
  kMotorFaultBadReply = 1U << 2,    // malformed or wrong-id reply
};

// Bus-wide fault bits.
enum BusFault : std::uint32_t {
  kBusFaultNone = 0,
  kBusFaultErrorPassive = 1U << 0,
  kBusFaultBusOff = 1U << 1,
  kBusFaultTxFailed = 1U << 2,
};

struct MotorSetCommand {
  std::array<MotorCommand, kMotorCount> motors{};
};

struct MotorSetReading {
  std::array<MotorReading, kMotorCount> motors{};
  std::array<std::uint32_t, kMotorCount> motor_faults{};
  std::array<std::uint64_t, kMotorCount> missed_replies{};  // totals
  std::uint32_t bus_faults = 0;
};

enum class DeviceStatus : std::uint8_t { kOk, kDegraded, kFault };

class MotorSet {
 public:
  virtual ~MotorSet() = default;
  // Setup phase (may block, may throw with a clear message): enter motor mode.
  virtual void enable() = 0;
  // Shutdown: a zero command, then leave motor mode. Never throws.
  virtual void disable() noexcept = 0;
  // One loop cycle: send one command per motor, collect the replies. No allocation, no
  // lock, no log, no throw.
  virtual DeviceStatus cycle(const MotorSetCommand& command, std::int64_t now_mono_ns,
                             MotorSetReading& reading) noexcept = 0;
};

}  // namespace satyrr::robot
