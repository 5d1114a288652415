#pragma once
// hmi_agent: the operator side. 1 kHz loop: read the HMI devices (force plate, torso
// actuators; or a scripted profile) -> HmiPipeline (CoP, kinematics, spring, mapping) ->
// write actuator forces and publish TeleopCommand. RobotState and ForceFeedback are taken at
// arrival on DDS listener threads; a status thread handles the operator's arm / e-stop /
// reset, publishes OperatorControl and LinkStats, and prints the status line.
#include <satyrr_msgs/ForceFeedbackPubSubTypes.h>
#include <satyrr_msgs/HmiStatePubSubTypes.h>
#include <satyrr_msgs/LinkStatsPubSubTypes.h>
#include <satyrr_msgs/OperatorControlPubSubTypes.h>
#include <satyrr_msgs/RobotStatePubSubTypes.h>
#include <satyrr_msgs/TeleopCommandPubSubTypes.h>

#include <atomic>
#include <memory>

#include "hmi_config.hpp"
#include "operator_fifo.hpp"
#include "robot_state_sample.hpp"
#include "satyrr/agent/loop_thread.hpp"
#include "satyrr/agent/options.hpp"
#include "satyrr/common/latest_slot.hpp"
#include "satyrr/dds/participant.hpp"
#include "satyrr/dds/sample_listener.hpp"
#include "satyrr/hmi/hmi_pipeline.hpp"
#include "satyrr/hmi_io/joystick.hpp"
#include "satyrr/hmi_io/sim_hmi_device.hpp"
#include "satyrr/link/link_monitor.hpp"

namespace satyrr::hmi {

class HmiAgent {
 public:
  HmiAgent(HmiAgentConfig cfg, agent::AgentOptions options);
  ~HmiAgent();
  int run();

 private:
  void on_robot_state(const satyrr::msg::RobotState& msg, std::int64_t rx_realtime_ns);
  void on_force_feedback(const satyrr::msg::ForceFeedback& msg);
  void step(std::uint64_t cycle, std::int64_t deadline_mono_ns);
  void compute_command(std::int64_t now, double t_s, bool link_up);
  void publish_hmi_state(bool link_up);
  void publish_link_stats();
  void publish_operator_control(bool session_ended);
  void handle_operator_words();
  std::string status_line() const;
  void print_summary() const;

  HmiAgentConfig cfg_;
  agent::AgentOptions options_;
  std::uint64_t session_id_;
  std::int64_t period_ns_;

  // Devices and the pure pipeline (input: devices).
  std::unique_ptr<HmiPipeline> pipeline_;
  std::unique_ptr<hmi_io::HmiDevice> device_;
  hmi_io::SimHmiDevice* sim_device_ = nullptr;  // simulated pilot (for the simulated operator)
  std::unique_ptr<hmi_io::JoystickDevice> joystick_;
  std::unique_ptr<OperatorFifo> fifo_;

  std::unique_ptr<dds::Participant> dds_;
  eprosima::fastdds::dds::DataWriter* command_writer_ = nullptr;
  eprosima::fastdds::dds::DataWriter* link_writer_ = nullptr;
  eprosima::fastdds::dds::DataWriter* operator_writer_ = nullptr;
  eprosima::fastdds::dds::DataWriter* hmi_state_writer_ = nullptr;
  std::unique_ptr<dds::SampleListener<satyrr::msg::RobotState>> state_listener_;
  std::unique_ptr<dds::SampleListener<satyrr::msg::LinkStats>> link_listener_;
  std::unique_ptr<dds::SampleListener<satyrr::msg::ForceFeedback>> ff_listener_;

  link::LinkMonitor link_;
  satyrr::msg::LinkStats link_msg_;
  std::uint32_t link_seq_ = 0;
  satyrr::msg::OperatorControl operator_msg_;
  std::uint32_t operator_seq_ = 0;

  // Listener threads -> loop.
  LatestSlot<RobotStateSample> state_slot_;
  LatestSlot<ForceFeedbackInput> ff_slot_;
  // Status thread -> loop (operator actions).
  std::atomic<std::int64_t> arm_from_mono_ns_{0};
  std::atomic<std::int64_t> arm_until_mono_ns_{0};
  std::atomic<bool> estop_{false};
  std::uint32_t estop_reset_count_ = 0;

  // Loop thread.
  HmiStepInput in_{};
  HmiStepOutput out_{};
  satyrr::msg::TeleopCommand command_msg_;
  satyrr::msg::HmiState hmi_state_msg_;
  std::atomic<std::uint32_t> command_seq_{0};
  std::uint32_t hmi_state_seq_ = 0;
  std::int64_t loop_start_mono_ns_ = 0;
  double script_start_s_ = -1.0;  // loop time when the robot was first driven (scripted input)
  RobotStateSample robot_{};
  std::uint32_t last_robot_state_ = 0xFFFFFFFFU;
  std::int64_t next_auto_arm_mono_ns_ = 0;
  std::uint32_t hmi_state_every_ = 10;
  std::uint64_t steps_ = 0;
  std::atomic<bool> link_up_{false};
  std::atomic<std::uint32_t> robot_state_seen_{0};
  std::atomic<std::uint32_t> robot_reason_seen_{0};
  std::atomic<std::uint64_t> arms_sent_{0};
  std::atomic<double> last_velocity_cmd_{0.0};
  std::atomic<double> robot_position_{0.0};
  std::atomic<std::uint32_t> stop_reason_{0};

  // Listener thread -> status thread.
  std::atomic<std::uint64_t> states_received_{0};
  std::atomic<std::uint64_t> robot_session_{0};
  std::atomic<std::uint64_t> robot_sessions_seen_{0};
  std::atomic<std::uint32_t> robot_rx_count_{0};
  std::atomic<std::uint32_t> robot_rx_first_{0};
  std::atomic<std::uint32_t> robot_rx_highest_{0};
  std::atomic<std::uint32_t> echoed_seq_{0};

  std::unique_ptr<agent::LoopThread> loop_;
};

}  // namespace satyrr::hmi
