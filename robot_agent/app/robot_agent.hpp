#pragma once
// robot_agent: receives TeleopCommand and OperatorControl at arrival (DDS listeners ->
// link monitor -> LatestSlots), runs the 833 Hz loop (read devices -> RobotCore: safety,
// estimate, balance -> write motors), publishes RobotState after each step; a status
// thread publishes LinkStats, saves the e-stop latch, reads the local e-stop, prints status.
#include <satyrr_msgs/LinkStatsPubSubTypes.h>
#include <satyrr_msgs/OperatorControlPubSubTypes.h>
#include <satyrr_msgs/RobotStatePubSubTypes.h>
#include <satyrr_msgs/TeleopCommandPubSubTypes.h>

#include <atomic>
#include <memory>
#include <vector>

#include "command_sample.hpp"
#include "robot_config.hpp"
#include "robot_core.hpp"
#include "robot_devices.hpp"
#include "robot_telemetry.hpp"
#include "satyrr/agent/loop_thread.hpp"
#include "satyrr/agent/options.hpp"
#include "satyrr/common/latest_slot.hpp"
#include "satyrr/common/spsc_ring.hpp"
#include "satyrr/dds/participant.hpp"
#include "satyrr/dds/sample_listener.hpp"
#include "satyrr/link/link_monitor.hpp"
#include "satyrr/robot/safety/estop_latch_store.hpp"

namespace satyrr::robot {

struct OperatorSample {
  std::uint64_t session_id = 0;
  bool estop = false;
  std::uint32_t estop_reset_count = 0;
  bool session_ended = false;
};

class RobotAgent {
 public:
  RobotAgent(RobotAgentConfig cfg, agent::AgentOptions options);
  ~RobotAgent();
  int run();

 private:
  void on_command(const satyrr::msg::TeleopCommand& msg, std::int64_t rx_realtime_ns);
  void on_operator(const satyrr::msg::OperatorControl& msg);
  void on_peer_link_stats(const satyrr::msg::LinkStats& msg);
  void step(std::uint64_t cycle, std::int64_t deadline_mono_ns);
  void fill_state(const RobotStepOutput& out);
  void publish_link_stats();
  void poll_local_estop();
  std::string status_line(const RobotTelemetry& t) const;
  void print_summary(const RobotTelemetry& t) const;

  RobotAgentConfig cfg_;
  agent::AgentOptions options_;
  std::uint64_t session_id_;
  std::int64_t period_ns_;
  std::int64_t start_mono_ns_;
  std::int64_t start_realtime_ns_;

  std::unique_ptr<safety::FileEstopLatchStore> latch_store_;
  std::unique_ptr<safety::EstopLatchSaver> latch_saver_;
  std::unique_ptr<RobotDevices> devices_;
  std::unique_ptr<RobotCore> core_;

  std::unique_ptr<dds::Participant> dds_;
  eprosima::fastdds::dds::DataWriter* state_writer_ = nullptr;
  eprosima::fastdds::dds::DataWriter* link_writer_ = nullptr;
  std::unique_ptr<dds::SampleListener<satyrr::msg::TeleopCommand>> command_listener_;
  std::unique_ptr<dds::SampleListener<satyrr::msg::OperatorControl>> operator_listener_;
  std::unique_ptr<dds::SampleListener<satyrr::msg::LinkStats>> link_listener_;

  link::LinkMonitor link_;
  satyrr::msg::LinkStats link_msg_;
  std::uint32_t link_seq_ = 0;

  // Listener threads -> loop.
  LatestSlot<CommandSample> command_slot_;
  LatestSlot<OperatorSample> operator_slot_;
  std::atomic<std::uint64_t> rx_session_{0};
  std::atomic<std::uint32_t> rx_unique_{0};
  std::atomic<std::uint32_t> rx_first_seq_{0};
  std::atomic<std::uint32_t> rx_highest_seq_{0};
  // Status thread -> loop: local e-stop input (a file on the robot computer).
  std::atomic<bool> local_estop_{false};
  std::atomic<bool> local_reset_{false};

  // Loop thread.
  RobotStepInput in_{};
  RobotStepOutput out_{};
  MotorSetCommand motor_command_{};
  satyrr::msg::RobotState state_msg_;
  CommandSample last_command_{};
  link::LinkSnapshot link_snapshot_{};
  std::uint32_t last_reset_count_ = 0;
  std::uint32_t state_seq_ = 0;
  std::atomic<std::uint64_t> commands_used_{0};
  RobotTelemetry telemetry_{};
  LatestSlot<RobotTelemetry> telemetry_slot_;
  SpscRing<SafetyTransition, 256> transitions_;
  std::uint32_t last_state_ = 0xFFFFFFFFU;

  // Status thread.
  std::vector<SafetyTransition> transition_log_;

  std::unique_ptr<agent::LoopThread> loop_;
};

}  // namespace satyrr::robot
