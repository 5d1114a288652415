#pragma once
// RobotLoop: one robot loop step, DDS-free, on the caller's thread with the time given to it,
// so the real-time agent, lock-step simulation, the test harnesses and the benchmark run the
// same code. Generic over its step core: RobotCore (safety supervisor + balance controller)
// in the agent; ControllerCore (the balance controller on a direct reference) in
// controller-level harnesses.
//
//   step(now, tick_now, fill):
//     device_now = devices.device_now_mono_ns(now)
//     devices.motors().cycle(the previous step's command, device_now, reading)
//     devices.imu().poll(device_now, imu)
//     fill(inputs)            // the DDS side's newest plain inputs: command sample, operator
//                             // sample and check-in, link snapshot, local e-stop, latch store
//                             // (after the devices were read: a command that arrives while
//                             // the motors answer is used)
//     core.step({reading, imu, command, link_input(link), estop, operator, store, now,
//                device_now, dt_s}, out)
//     next command = out.motors          // sent by the next step's cycle()
//     devices.tick(period_ns, tick_now)  // lock-step: the plant advances one period
//
// The motors' cycle is their write and their read at once: the command computed in step k
// reaches the motors in step k + 1. No allocation, lock, log, throw or clock read in step().
#include <cstdint>
#include <utility>

#include "satyrr/link/link_snapshot.hpp"
#include "satyrr/robot/loop/command_sample.hpp"
#include "satyrr/robot/loop/robot_step.hpp"
#include "satyrr/robot/loop_devices.hpp"
#include "satyrr/robot/safety/operator_authority.hpp"

namespace satyrr::robot {

struct LoopPeriod {
  std::int64_t period_ns = 0;  // what the devices tick by (the plant's step in lock-step)
  double dt_s = 0.0;           // the core's dt_s
};
// The agent: period_ns = round(1e9 / rate_hz), dt_s = period_ns * 1e-9.
LoopPeriod loop_period_from_rate(double rate_hz) noexcept;
// Controller-level harnesses: dt_s = period_s exactly (the controller's own loop_period_s),
// period_ns = round(period_s * 1e9).
LoopPeriod loop_period_from_seconds(double period_s) noexcept;

// What the DDS side hands to a step, as plain structs. They persist between steps.
struct RobotLoopInputs {
  bool command_present = false;  // a command has arrived (any session, any time)
  CommandSample command;         // the newest one (valid when present)
  // OperatorControl as the edge's OperatorIntake sorted it (safety/operator_intake.hpp):
  bool operator_present = false;       // a sample of the controlling session's participant arrived
  OperatorSample operator_sample;      // its newest (valid when present)
  std::uint64_t estop_assertions = 0;  // e-stop assertions from any HMI writer (a count)
  OperatorSample estop_assertion;      // the newest of them
  std::uint64_t reset_requests = 0;    // explicit reset requests (a count)
  OperatorSample reset_request;        // the newest of them
  bool authenticated_hmis = false;     // DDS Security on: every HMI writer is an HMI identity
  link::LinkSnapshot link;             // the robot's link monitor (rx = TeleopCommand)
  bool local_estop = false;            // the local e-stop input is asserted
  bool local_reset = false;            // a local reset request (one step)
  bool shutdown = false;               // the agent is stopping: settle then cut (kept once set)
  bool no_compatible_hmi = false;      // hello topic: only HMIs of another protocol major seen
  bool checkin_present = false;        // an OperatorControl of the command session has arrived
  OperatorCheckin checkin;             // its newest arrival (valid when present)
  bool latch_save_failed = false;      // status thread: the e-stop latch store's last save failed
};

// The window loss of the link snapshot counts as evidence once this many commands were
// received or lost.
inline constexpr std::uint64_t kLinkLossMinSamples = 50;

// The supervisor's view of the link: window loss (valid from kLinkLossMinSamples samples
// on) and the one-way latency p99 of the received commands.
safety::LinkInput link_input(const link::LinkSnapshot& snapshot) noexcept;

// The operator's OperatorControl and the local e-stop input as the supervisor's EstopInput:
// the HMI part decided by safety::OperatorAuthority (who latched, who may reset) from the
// edge's sorted samples and the supervisor's latch after the previous step; the local inputs
// as they are.
class EstopMapping {
 public:
  // `last`: the supervisor's output of the previous step (its latch and control binding).
  const safety::EstopInput& update(const RobotLoopInputs& in, const safety::SafetyOutput& last,
                                   std::int64_t now_mono_ns) noexcept;
  const safety::OperatorAuthority& authority() const noexcept { return authority_; }

 private:
  safety::EstopInput estop_{};
  safety::OperatorAuthority authority_;
};

// The operator's check-in (as the edge delivered it) and enable as the supervisor's
// OperatorInput. The enable is a change of enable_count within one session: the first
// sample of a session (a new or restarted HMI, or the durable sample a restarted robot
// reads) only sets the baseline, so nothing enables by itself at start-up.
class OperatorMapping {
 public:
  const safety::OperatorInput& update(const RobotLoopInputs& in) noexcept;

 private:
  safety::OperatorInput op_{};
  bool seen_ = false;
  std::uint64_t enable_session_ = 0;
  std::uint32_t last_enable_count_ = 0;
};

template <RobotStepCore Core>
class RobotLoop {
 public:
  // `devices` must outlive the loop; the core is built in place from `core_args`.
  template <class... CoreArgs>
  RobotLoop(LoopDevices& devices, LoopPeriod period, CoreArgs&&... core_args)
      : devices_(devices), period_(period), core_(std::forward<CoreArgs>(core_args)...) {}
  RobotLoop(const RobotLoop&) = delete;
  RobotLoop& operator=(const RobotLoop&) = delete;

  // One step at the robot computer's `now_mono_ns`; the devices tick to `tick_mono_ns` (the
  // loop's deadline in real time, ignored in lock-step). `fill(RobotLoopInputs&)` (noexcept)
  // updates the DDS side's inputs after the devices were read.
  template <class Fill>
  void step(std::int64_t now_mono_ns, std::int64_t tick_mono_ns, Fill&& fill) noexcept {
    static_assert(noexcept(fill(inputs_)), "RobotLoop::step: the input filler must be noexcept");
    const std::int64_t device_now = devices_.device_now_mono_ns(now_mono_ns);
    motors_status_ = devices_.motors().cycle(motor_command_, device_now, in_.motors);
    imu_status_ = devices_.imu().poll(device_now, in_.imu);

    fill(inputs_);
    in_.command_present = inputs_.command_present;
    if (inputs_.command_present) in_.command = inputs_.command;
    in_.link = link_input(inputs_.link);
    in_.estop = estop_.update(inputs_, out_.safety, now_mono_ns);
    in_.peers.no_compatible_hmi = inputs_.no_compatible_hmi;
    in_.op = operator_.update(inputs_);
    in_.store.latch_save_failed = inputs_.latch_save_failed;
    in_.now_mono_ns = now_mono_ns;
    in_.device_now_mono_ns = device_now;
    in_.dt_s = period_.dt_s;

    core_.step(in_, out_);
    motor_command_ = out_.motors;
    devices_.tick(period_.period_ns, tick_mono_ns);
    ++steps_;
  }
  // One step with the inputs as they are (see inputs()).
  void step(std::int64_t now_mono_ns, std::int64_t tick_mono_ns) noexcept {
    step(now_mono_ns, tick_mono_ns, [](RobotLoopInputs&) noexcept {});
  }

  RobotLoopInputs& inputs() { return inputs_; }
  const RobotLoopInputs& inputs() const { return inputs_; }
  Core& core() { return core_; }
  const Core& core() const { return core_; }
  LoopDevices& devices() { return devices_; }
  LoopPeriod period() const { return period_; }
  // Of the last step: what the core saw, what it decided, the devices' status.
  const RobotStepInput& core_input() const { return in_; }
  const RobotStepOutput& output() const { return out_; }
  const EstopMapping& estop_mapping() const { return estop_; }
  DeviceStatus motors_status() const { return motors_status_; }
  DeviceStatus imu_status() const { return imu_status_; }
  std::uint64_t steps() const { return steps_; }

 private:
  LoopDevices& devices_;
  const LoopPeriod period_;
  Core core_;
  RobotLoopInputs inputs_{};
  EstopMapping estop_;
  OperatorMapping operator_;
  RobotStepInput in_{};
  RobotStepOutput out_{};
  MotorSetCommand motor_command_{};  // computed by the last step, sent by the next cycle
  DeviceStatus motors_status_ = DeviceStatus::kOk;
  DeviceStatus imu_status_ = DeviceStatus::kOk;
  std::uint64_t steps_ = 0;
};

}  // namespace satyrr::robot
