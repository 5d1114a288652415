#pragma once
// The operator side's step, without DDS, threads or clocks: what hmi_agent does every 1 ms
// between taking the newest RobotState / ForceFeedback and publishing the TeleopCommand.
// The caller gives the time and the newest samples; the step, on the caller's thread:
//   link: up while the newest RobotState is younger than link_timeout_s; down: the set-point
//         is stopped (mode kStop, motion zeroed) and the stop reason is kLinkDown unless the
//         input gave one of its own;
//   input, devices: the operator's view of the robot to the HMI device (a simulated operator
//         acts on it), read the device (and joystick) -> HmiPipeline -> write the actuator
//         forces; force feedback reaches the pipeline only while the link is up (it ramps out
//         on a loss; the local spring stays), and renders only while the robot is driven and
//         the operator has it on;
//   input, scripted: stand still (velocity mode, zero) until the robot is driven, then play
//         the profile from that moment;
//   arming: arm_request is held for arm_pulse_s from each operator press; with auto_arm, a
//         press kAutoArmDelayNs after the robot's state last changed while it waits to be
//         armed, repeated every kAutoArmRepeatNs until it is driven (arming acts on a rising
//         edge, so the robot first sees arm_request low in this session's stream).
// No allocation, lock, log, clock read or throw in step().
#include <cstdint>
#include <memory>
#include <string>

#include "satyrr/common/teleop_setpoint.hpp"
#include "satyrr/hmi/hmi_device.hpp"
#include "satyrr/hmi/hmi_pipeline.hpp"
#include "satyrr/hmi/joystick_input.hpp"
#include "satyrr/hmi/loop/robot_state_sample.hpp"
#include "satyrr/hmi/loop/scripted_profile.hpp"

namespace satyrr::hmi {

enum class InputKind { kScripted, kDevices };

struct OperatorConfig {
  bool auto_arm = false;  // simulated operator: arm whenever the robot waits for it
                          // (refused with a real HMI backend: I/O controller, joystick)
  std::string fifo;       // named pipe for "arm" / "estop" / "reset" / "enable" (empty: none)
  double checkin_period_s = 0.05;  // OperatorControl re-published this often: the robot's
                                   // e-stop check-in (at least 10 Hz)
  double arm_pulse_s = 0.2;        // arm_request stays set this long after "arm"
  double link_timeout_s = 0.5;     // no RobotState this long: link down (stop, drop force feedback)
  double hmi_state_rate_hz = 100.0;
};

struct HmiLoopConfig {
  InputKind input = InputKind::kDevices;
  ScriptedProfile script;  // input kScripted
  HmiConfig core;          // input kDevices: the pipeline's configuration
  OperatorConfig op;
  double period_s = 0.001;  // the pipeline's dt
};

inline constexpr std::int64_t kAutoArmDelayNs = 300'000'000;
inline constexpr std::int64_t kAutoArmRepeatNs = 1'000'000'000;

struct HmiLoopInput {
  RobotStateSample robot;             // newest RobotState taken (kept until a newer one)
  std::uint64_t robot_samples = 0;    // RobotStates taken so far (0: none yet)
  ForceFeedbackInput force_feedback;  // newest ForceFeedback (present = false: none yet)
  passivity::RemotePort robot_port;  // the robot's newest PassivityPort (present = false: none yet)
  bool feedback_enable = true;       // the operator's force-feedback switch
  std::int64_t arm_press_mono_ns =
      0;  // the operator's newest "arm" (0: none); a new value starts a pulse
  std::int64_t now_realtime_ns = 0;  // sample stamp of a scripted set-point
};

struct HmiLoopOutput {
  TeleopSetpoint setpoint;  // to publish (arm_request included)
  bool scripted = false;    // the set-point's source: the script (else pipeline.source)
  std::int64_t sample_stamp_realtime_ns = 0;
  StopReason stop_reason = StopReason::kNone;
  bool link_up = false;
  // The velocity set-point was cut to the robot's announced limits this step (its top speed
  // or yaw-rate cap, RobotState): the operator asks for more than this robot can do.
  bool capped_by_robot = false;
  HmiStepOutput pipeline;  // input kDevices: this step's pipeline output (default when scripted)
};

// `s` within the limits `robot` announces (velocity mode; 0: not announced, not capped);
// `capped` tells whether anything was cut.
TeleopSetpoint within_robot_limits(const TeleopSetpoint& s, const RobotStateSample& robot,
                                   bool& capped) noexcept;

class HmiLoop {
 public:
  // Input kDevices needs `device` (and `joystick` when the pilot's source is the joystick);
  // both are the caller's and outlive the loop. Setup: throws std::invalid_argument when a
  // device is missing, and as HmiPipeline on an inconsistent geometry.
  HmiLoop(const HmiLoopConfig& config, HmiDevice* device, JoystickInput* joystick);

  const HmiLoopOutput& step(std::int64_t now_mono_ns, const HmiLoopInput& in) noexcept;
  const HmiLoopOutput& output() const noexcept { return out_; }
  const HmiLoopConfig& config() const noexcept { return config_; }

 private:
  void compute_setpoint(std::int64_t now, const HmiLoopInput& in) noexcept;
  void update_arming(std::int64_t now, const HmiLoopInput& in) noexcept;

  HmiLoopConfig config_;
  HmiDevice* device_;
  JoystickInput* joystick_;
  std::unique_ptr<HmiPipeline> pipeline_;
  std::int64_t arm_pulse_ns_;
  HmiStepInput step_in_{};
  HmiLoopOutput out_{};
  bool script_started_ = false;
  std::int64_t script_start_mono_ns_ = 0;  // when the robot was first driven (scripted input)
  std::int64_t last_arm_press_mono_ns_ = 0;
  std::int64_t arm_from_mono_ns_ = 0;
  std::int64_t arm_until_mono_ns_ = 0;
  std::uint32_t last_robot_state_ = 0xFFFFFFFFU;
  std::int64_t next_auto_arm_mono_ns_ = 0;
};

}  // namespace satyrr::hmi
