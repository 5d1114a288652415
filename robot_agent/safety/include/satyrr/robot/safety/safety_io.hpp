#pragma once
// Plain input and output of SafetySupervisor::step, filled by the robot agent's loop from
// the command slot, the link monitor, the device layer and the balance controller.
// Trivially copyable: no strings, no containers.
#include <cstdint>
#include <limits>

#include "satyrr/common/teleop_setpoint.hpp"
#include "satyrr/common/writer_id.hpp"
#include "satyrr/robot/safety/control_binding.hpp"
#include "satyrr/robot/safety/estop_latch.hpp"
#include "satyrr/robot/safety/safety_state.hpp"

namespace satyrr::robot::safety {

// The newest TeleopCommand as the loop sees it (raw values: the supervisor checks them).
struct CommandInput {
  bool present = false;          // a command has been received at all
  double age_s = 0.0;            // now - reception stamp (robot monotonic clock)
  std::uint64_t session_id = 0;  // StreamHeader.session_id (never 0 when present)
  std::uint32_t seq = 0;
  WriterId writer;  // the DataWriter that wrote it (control binds to it at arm)
  TeleopSetpoint setpoint;
};

// From the link monitor (robot side). An invalid metric is no evidence either way; NaN
// counts as invalid.
struct LinkInput {
  bool loss_valid = false;
  double loss_percent_window = 0.0;
  bool latency_valid = false;
  double latency_p99_ms = 0.0;  // one-way when available, else RTT
};

struct EstopInput {
  bool hmi_estop = false;              // HMI's latched e-stop flag (reliable, durable topic)
  bool hmi_reset = false;              // HMI's explicit reset request (acts on its rising edge)
  bool local_estop = false;            // local e-stop input asserted (the cause, while held)
  bool local_reset = false;            // local reset input (acts on its rising edge)
  std::uint64_t ended_session_id = 0;  // a session that announced its end (0: none)
  // The agent is shutting down (SIGTERM): the e-stop's settle-then-cut without a latch
  // (nothing persisted; reported as ESTOPPED, kEstopLocal). Never cleared once set.
  bool shutdown = false;
};

struct DeviceInput {
  std::uint32_t motor_silent_mask = 0;  // bit i: motor i did not answer (robot I/O)
  double imu_age_s = std::numeric_limits<double>::infinity();  // since last IMU sample
  bool can_bus_off = false;
  bool torque_saturated = false;  // controller: a torque limit clipped this step
  bool speed_saturated = false;   // controller: a motor speed limit reached this step
};

struct ControllerInput {
  bool ready = false;   // balance controller up: estimate valid, robot within engage window
  bool fallen = false;  // controller's fall detector
  double measured_forward_speed_mps = 0.0;
  double reference_forward_speed_mps = 0.0;   // the controller's xd_des and xdd_des (its
  double reference_forward_accel_mps2 = 0.0;  // stop ramp: done when both are near zero)
  // The body reached the height the supervisor asked for (SafetyOutput::lower_body) and
  // settled there.
  bool height_settled = false;
};

// From the hello topic (idl/Hello.idl): the HMIs that announced themselves.
struct PeerInput {
  // HMIs were seen and none of those alive speaks this robot's protocol major: arming is
  // refused (command_status kNoCompatibleHmi). False when no HMI announced itself at all.
  bool no_compatible_hmi = false;
};

// The operator's OperatorControl as check-in and enable (the DDS edge delivers only the
// arrival time of the command session's samples; the enable is a change of enable_count
// within one session, mapped by the robot loop).
struct OperatorInput {
  bool checkin_present = false;  // an OperatorControl of checkin_session_id arrived
  std::uint64_t checkin_session_id = 0;
  std::int64_t checkin_rx_mono_ns = 0;  // its newest arrival (robot monotonic clock)
  bool enable = false;                  // the operator's "enable" (this step only)
};

// The e-stop latch store, as the status thread last found it.
struct StoreInput {
  bool latch_save_failed = false;  // the last save (or the start-up probe) failed
};

struct SafetyInput {
  std::int64_t now_mono_ns = 0;
  CommandInput command;
  LinkInput link;
  EstopInput estop;
  DeviceInput devices;
  ControllerInput controller;
  PeerInput peers;
  OperatorInput op;
  StoreInput store;
};

// Bits of SafetyOutput::fault_flags: the supervisor's judgements, bits 0..7 of
// RobotState.device_fault_flags (RobotState.msg; the devices' own bits are above them,
// device_fault_flags.hpp). A silent motor is its own motor's no-reply bit there.
inline constexpr std::uint32_t kFaultImuStale = 1u << 0;
inline constexpr std::uint32_t kFaultCanBusOff = 1u << 1;
inline constexpr std::uint32_t kFaultTorqueLimitHeld = 1u << 2;
inline constexpr std::uint32_t kFaultSpeedLimitHeld = 1u << 3;
inline constexpr std::uint32_t kFaultFallen = 1u << 4;
inline constexpr std::uint32_t kFaultSupervisorMask = 0xFFu;

struct SafetyCounters {
  std::uint64_t transitions = 0;
  std::uint64_t rejected_foreign_commands = 0;  // distinct (session, seq) rejected
  std::uint64_t rejected_foreign_writer = 0;    // distinct seqs of the controlling session from
                                                // another writer (control_binding.hpp)
  std::uint64_t invalid_commands = 0;           // distinct commands non-finite/out of range
  std::uint64_t refused_estop_resets = 0;       // reset edges while a cause persisted
  std::uint64_t refused_enables = 0;            // operator enables that could not start balancing
};

struct SafetyOutput {
  SafetyState state = SafetyState::kIdle;
  SafetyReason reason = SafetyReason::kStartup;  // reason of the last transition
  MotorMode motor_mode = MotorMode::kDamped;
  // The command of this step may drive the reference generator.
  bool commands_drive = false;
  SafetyReason command_status = SafetyReason::kNoCommand;  // kNone when it drives
  // Reference generator: speed cap (+inf: none beyond the top speed; degraded; 0 when not
  // driving) and, when ramp_to_zero, ramp the reference velocity to 0 at ramp_decel_mps2
  // with jerk limit ramp_jerk_mps3 (the stop profile of the state). A lowered cap is
  // approached with the same profile, never by a step.
  double speed_cap_mps = 0.0;
  bool ramp_to_zero = true;
  double ramp_decel_mps2 = 0.0;
  double ramp_jerk_mps3 = 0.0;
  bool standstill = false;  // |measured speed| < standstill_speed_mps
  // ESTOPPED's settle phase: lower the body to the controller's minimum height (balancing,
  // at standstill) before the motors are damped.
  bool lower_body = false;
  std::uint64_t controller_session_id = 0;  // 0: nobody holds control
  ControlBinding control;                   // the controlling session and the writer that armed it
  EstopLatch latch;
  bool latch_changed = false;       // latch differs from the previous step
  std::uint64_t latch_version = 0;  // +1 on every latch change (status thread saves on change)
  std::uint32_t fault_flags = 0;
  SafetyCounters counters;
};

}  // namespace satyrr::robot::safety
