#pragma once
// robot_agent: receives TeleopCommand at arrival (DDS listener -> LatestSlot), runs the
// 833 Hz loop (read -> estimate -> control -> write), publishes RobotState after each step.
#include <satyrr_msgs/LinkStatsPubSubTypes.h>
#include <satyrr_msgs/RobotStatePubSubTypes.h>
#include <satyrr_msgs/TeleopCommandPubSubTypes.h>

#include <atomic>
#include <memory>

#include "command_sample.hpp"
#include "robot_config.hpp"
#include "satyrr/agent/loop_thread.hpp"
#include "satyrr/agent/options.hpp"
#include "satyrr/common/latest_slot.hpp"
#include "satyrr/dds/participant.hpp"
#include "satyrr/dds/sample_listener.hpp"
#include "satyrr/link/link_monitor.hpp"

namespace satyrr::robot {

class RobotAgent {
 public:
  RobotAgent(RobotAgentConfig cfg, agent::AgentOptions options);
  ~RobotAgent();
  // Runs until the duration elapses or a shutdown signal arrives; returns the exit code.
  int run();

 private:
  void on_command(const satyrr::msg::TeleopCommand& msg, std::int64_t rx_realtime_ns);
  void on_peer_link_stats(const satyrr::msg::LinkStats& msg);
  void publish_link_stats();
  void step(std::uint64_t cycle, std::int64_t deadline_mono_ns);
  std::string status_line() const;
  void print_summary() const;

  RobotAgentConfig cfg_;
  agent::AgentOptions options_;
  std::uint64_t session_id_;

  std::unique_ptr<dds::Participant> dds_;
  eprosima::fastdds::dds::DataWriter* state_writer_ = nullptr;
  eprosima::fastdds::dds::DataWriter* link_writer_ = nullptr;
  std::unique_ptr<dds::SampleListener<satyrr::msg::TeleopCommand>> command_listener_;
  std::unique_ptr<dds::SampleListener<satyrr::msg::LinkStats>> link_listener_;

  // Counted at arrival on the command listener thread; used by the loop; published by the
  // status thread.
  link::LinkMonitor link_;
  satyrr::msg::LinkStats link_msg_;
  std::uint32_t link_seq_ = 0;

  // Listener thread -> loop thread.
  LatestSlot<CommandSample> command_slot_;
  // Listener-thread counters of the current command session, echoed in RobotState.
  std::atomic<std::uint64_t> rx_session_{0};
  std::atomic<std::uint32_t> rx_unique_{0};
  std::atomic<std::uint32_t> rx_first_seq_{0};
  std::atomic<std::uint32_t> rx_highest_seq_{0};

  // Loop-thread state.
  satyrr::msg::RobotState state_msg_;
  CommandSample last_command_{};
  std::uint32_t state_seq_ = 0;
  std::atomic<std::uint64_t> commands_used_{0};

  std::unique_ptr<agent::LoopThread> loop_;
};

}  // namespace satyrr::robot
