#pragma once
// hmi_agent: the operator side. 1 kHz loop: read inputs -> compute the command -> publish
// TeleopCommand after the step; RobotState is taken at arrival on the DDS listener thread.
#include <satyrr_msgs/LinkStatsPubSubTypes.h>
#include <satyrr_msgs/RobotStatePubSubTypes.h>
#include <satyrr_msgs/TeleopCommandPubSubTypes.h>

#include <atomic>
#include <memory>

#include "hmi_config.hpp"
#include "satyrr/agent/loop_thread.hpp"
#include "satyrr/agent/options.hpp"
#include "satyrr/dds/participant.hpp"
#include "robot_state_sample.hpp"
#include "satyrr/common/latest_slot.hpp"
#include "satyrr/dds/sample_listener.hpp"
#include "satyrr/link/link_monitor.hpp"

namespace satyrr::hmi {

class HmiAgent {
 public:
  HmiAgent(HmiAgentConfig cfg, agent::AgentOptions options);
  ~HmiAgent();
  int run();

 private:
  void on_robot_state(const satyrr::msg::RobotState& msg, std::int64_t rx_realtime_ns);
  void step(std::uint64_t cycle, std::int64_t deadline_mono_ns);
  void publish_link_stats();
  std::string status_line() const;
  void print_summary() const;

  HmiAgentConfig cfg_;
  agent::AgentOptions options_;
  std::uint64_t session_id_;

  std::unique_ptr<dds::Participant> dds_;
  eprosima::fastdds::dds::DataWriter* command_writer_ = nullptr;
  eprosima::fastdds::dds::DataWriter* link_writer_ = nullptr;
  std::unique_ptr<dds::SampleListener<satyrr::msg::RobotState>> state_listener_;
  std::unique_ptr<dds::SampleListener<satyrr::msg::LinkStats>> link_listener_;

  // Counted at arrival on the state listener thread (with the echo: RTT and clock offset);
  // used by the loop; published by the status thread.
  link::LinkMonitor link_;
  satyrr::msg::LinkStats link_msg_;
  std::uint32_t link_seq_ = 0;
  LatestSlot<RobotStateSample> state_slot_;
  RobotStateSample robot_{};  // loop thread: newest state used

  // Loop thread.
  satyrr::msg::TeleopCommand command_msg_;
  std::atomic<std::uint32_t> command_seq_{0};
  std::int64_t loop_start_mono_ns_ = 0;

  // Listener thread -> status thread.
  std::atomic<std::uint64_t> states_received_{0};
  std::atomic<std::uint64_t> robot_session_{0};
  std::atomic<std::uint32_t> robot_rx_count_{0};     // robot's count of our commands
  std::atomic<std::uint32_t> robot_rx_first_{0};
  std::atomic<std::uint32_t> robot_rx_highest_{0};
  std::atomic<std::uint32_t> echoed_seq_{0};

  std::unique_ptr<agent::LoopThread> loop_;
};

}  // namespace satyrr::hmi
