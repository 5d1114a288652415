#pragma once
// hmi_agent: the operator side. 1 kHz loop thread: the newest RobotState and ForceFeedback
// from the DDS edge -> HmiLoop (devices or script -> set-point, link and arming policy) ->
// TeleopCommand (and HmiState at its rate) through the DDS edge. The status thread handles the
// operator's arm / e-stop / reset / enable and publishes OperatorControl every
// operator.checkin_period_s (the robot's e-stop check-in; a beat of the status loop), and
// LinkStats and the status line at its tick.
#include <atomic>
#include <memory>
#include <string>
#include <vector>

#include "hmi_agent_config.hpp"
#include "hmi_dds_edge.hpp"
#include "operator_fifo.hpp"
#include "satyrr/agent/agent_identity.hpp"
#include "satyrr/agent/loop_thread.hpp"
#include "satyrr/agent/options.hpp"
#include "satyrr/common/histogram.hpp"
#include "satyrr/common/publish_pacer.hpp"
#include "satyrr/hmi/hmi_device.hpp"
#include "satyrr/hmi/loop/hmi_loop.hpp"
#include "satyrr/hmi_io/joystick.hpp"
#include "satyrr/recorder/agent_recording.hpp"

namespace satyrr::hmi {

class HmiAgent {
 public:
  HmiAgent(HmiAgentConfig cfg, agent::AgentOptions options);
  ~HmiAgent();
  int run();

 private:
  void step();
  void publish_operator_control(bool session_ended);
  void wait_robot_released(std::int64_t timeout_ns);
  void handle_operator_words();
  void force_feedback_bookkeeping(const HmiLoopOutput& out, std::int64_t now_mono_ns);
  std::string status_line() const;
  void print_summary() const;

  HmiAgentConfig cfg_;
  agent::AgentOptions options_;
  agent::AgentIdentity id_;
  std::uint32_t hmi_state_every_ = 10;

  // Devices (input: devices), the operator loop, the operator's FIFO, DDS.
  std::unique_ptr<hmi::HmiDevice> device_;
  std::unique_ptr<hmi_io::JoystickDevice> joystick_;
  std::unique_ptr<HmiLoop> hmi_loop_;
  std::unique_ptr<OperatorFifo> fifo_;
  std::unique_ptr<recorder::AgentRecording>
      recording_;                     // `recording:`, fed by the edge: outlives it
  std::unique_ptr<HmiDdsEdge> edge_;  // made on the DDS set-up thread (its threads' priority)
  std::vector<std::string> dds_warnings_;

  // Status thread -> loop (operator actions).
  std::atomic<std::int64_t> arm_press_mono_ns_{0};
  std::atomic<bool> estop_{false};
  std::uint32_t estop_reset_count_ = 0;  // status thread only (FIFO and check-in beat)
  std::uint32_t enable_count_ = 0;       // status thread only
  std::uint64_t operator_controls_sent_ = 0;
  std::atomic<std::uint64_t> arms_sent_{0};
  std::atomic<bool> feedback_enable_{true};  // "feedback_on" / "feedback_off"

  // Loop thread: force feedback (FORCE_FEEDBACK.md), read by the summary after the loop stopped.
  PublishPacer port_pacer_{0.0};
  Histogram ff_latency_ns_;  // robot sample -> HMI render, per new sample rendered
  std::int64_t last_ff_stamp_ = 0;
  double ff_max_abs_force_n_ = 0.0;  // rendered
  double ff_min_observed_energy_j_ = 0.0;
  std::uint64_t ff_dissipating_steps_ = 0;
  double ff_max_abs_scaled_n_ = 0.0;  // gain x received estimate
  double ff_tracking_sq_sum_ = 0.0;   // (rendered - scaled)^2 over fully ramped-in steps
  std::uint64_t ff_tracking_steps_ = 0;
  passivity::PortEnergies ff_port_{};

  // Loop thread.
  HmiLoopInput in_{};
  std::uint64_t steps_ = 0;
  // Loop thread -> status thread.
  std::atomic<bool> link_up_{false};
  std::atomic<std::uint32_t> robot_state_seen_{0};
  std::atomic<std::uint32_t> robot_reason_seen_{0};
  std::atomic<std::uint32_t> robot_faults_seen_{0};  // RobotState.device_fault_flags
  std::atomic<double> last_velocity_cmd_{0.0};
  std::atomic<double> robot_position_{0.0};

  std::unique_ptr<agent::LoopThread> loop_;
};

}  // namespace satyrr::hmi
