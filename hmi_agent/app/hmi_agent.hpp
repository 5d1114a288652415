#pragma once
// hmi_agent: the operator side. 1 kHz loop: read inputs -> compute the command -> publish
// TeleopCommand after the step; RobotState is taken at arrival on the DDS listener thread.
#include <satyrr_msgs/RobotStatePubSubTypes.h>
#include <satyrr_msgs/TeleopCommandPubSubTypes.h>

#include <atomic>
#include <memory>

#include "hmi_config.hpp"
#include "satyrr/agent/loop_thread.hpp"
#include "satyrr/agent/options.hpp"
#include "satyrr/dds/participant.hpp"
#include "satyrr/dds/sample_listener.hpp"

namespace satyrr::hmi {

class HmiAgent {
 public:
  HmiAgent(HmiAgentConfig cfg, agent::AgentOptions options);
  ~HmiAgent();
  int run();

 private:
  void on_robot_state(const satyrr::msg::RobotState& msg, std::int64_t rx_realtime_ns);
  void step(std::uint64_t cycle, std::int64_t deadline_mono_ns);
  std::string status_line() const;
  void print_summary() const;

  HmiAgentConfig cfg_;
  agent::AgentOptions options_;
  std::uint64_t session_id_;

  std::unique_ptr<dds::Participant> dds_;
  eprosima::fastdds::dds::DataWriter* command_writer_ = nullptr;
  std::unique_ptr<dds::SampleListener<satyrr::msg::RobotState>> state_listener_;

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
  std::atomic<std::int64_t> last_rtt_ns_{-1};

  std::unique_ptr<agent::LoopThread> loop_;
};

}  // namespace satyrr::hmi
