#pragma once
// hmi_agent's DDS edge: the topics the HMI writes and reads, each message converted to and
// from the loop's plain structs exactly once here. RobotState and ForceFeedback are taken at
// arrival on the DDS listener threads (link monitor arrival side, the robot's echo of our
// commands, the counters below) and handed to the loop through LatestSlots.
//   loop thread:   read_inputs -> HmiLoop::step -> publish_command (+ publish_hmi_state)
//   status thread: publish_operator_control, publish_link_stats, counters, link, robot_link
//                  (the robot's LinkStats: its view of the command link), peers,
//                  deserialise_failures
//   hello topic (agent::HelloExchange): the HMI announces itself and reads the peers'.
#include <satyrr_msgs/ForceFeedbackPubSubTypes.h>
#include <satyrr_msgs/HmiStatePubSubTypes.h>
#include <satyrr_msgs/LinkStatsPubSubTypes.h>
#include <satyrr_msgs/OperatorControlPubSubTypes.h>
#include <satyrr_msgs/PassivityPortPubSubTypes.h>
#include <satyrr_msgs/RobotStatePubSubTypes.h>
#include <satyrr_msgs/TeleopCommandPubSubTypes.h>

#include <atomic>
#include <cstdint>
#include <memory>
#include <satyrr_msgs/wire.hpp>

#include "satyrr/agent/agent_identity.hpp"
#include "satyrr/agent/hello_exchange.hpp"
#include "satyrr/agent/link_publishing.hpp"
#include "satyrr/agent/passivity_wire.hpp"
#include "satyrr/agent/wire_report.hpp"
#include "satyrr/common/latest_slot.hpp"
#include "satyrr/dds/participant.hpp"
#include "satyrr/dds/reader_endpoint.hpp"
#include "satyrr/hmi/loop/hmi_loop.hpp"
#include "satyrr/link/link_monitor.hpp"
#include "satyrr/recorder/agent_recording.hpp"
#include "satyrr/recorder/record_tap.hpp"
#include "satyrr/recorder/sink_tap.hpp"
#include "satyrr/topics/topic_table.hpp"

namespace satyrr::hmi {

// What arrived from the robot, counted at arrival on the RobotState listener thread (the
// status thread reads a snapshot).
struct HmiRxCounters {
  std::uint64_t robot_states = 0;         // RobotStates used (new, in order)
  std::uint64_t robot_session_id = 0;     // the robot session of the newest one
  std::uint64_t robot_sessions_seen = 0;  // robot restarts seen (new sessions)
  // From the robot's echo of this session's commands (RobotState.cmd_*, echo.seq).
  std::uint32_t robot_received_unique = 0;
  std::uint32_t robot_first_seq = 0;
  std::uint32_t robot_highest_seq = 0;
  std::uint32_t last_echoed_seq = 0;
};

class HmiDdsEdge {
 public:
  // With `recording` (the agent's own, or null) every sample this edge writes or takes goes
  // into it too (recorder::RecordTap, one per topic and thread); the caller starts it after.
  HmiDdsEdge(const dds::DdsConfig& dds, const link::LinkMonitorConfig& link,
             const agent::AgentIdentity& id, recorder::AgentRecording* recording = nullptr);
  ~HmiDdsEdge();
  HmiDdsEdge(const HmiDdsEdge&) = delete;
  HmiDdsEdge& operator=(const HmiDdsEdge&) = delete;

  // Loop thread. The newest RobotState (left unchanged while none arrived) and ForceFeedback
  // into `in`; the link monitor's use side counts the RobotStates taken.
  void read_inputs(std::int64_t now_mono_ns, HmiLoopInput& in) noexcept;
  void publish_command(const HmiLoopOutput& out, std::int64_t now_realtime_ns) noexcept;
  void publish_hmi_state(const HmiLoopOutput& out, bool estop,
                         std::int64_t now_realtime_ns) noexcept;
  // Loop thread, paced (force_feedback.passivity.port_rate_hz): the HMI's port of the
  // passivity network, with the ForceFeedback sample it rendered (latency, FORCE_FEEDBACK.md).
  void publish_port(const HmiLoopOutput& out, std::int64_t sample_realtime_ns) noexcept;
  std::uint32_t commands_sent() const noexcept {
    return command_seq_.load(std::memory_order_relaxed);
  }
  // ForceFeedback / PassivityPort samples dropped: not of the robot session in use.
  std::uint64_t rejected_feedback() const noexcept {
    return rejected_feedback_.load(std::memory_order_relaxed);
  }

  // Status thread.
  void publish_operator_control(bool estop, std::uint32_t estop_reset_count,
                                std::uint32_t enable_count, bool session_ended);
  // Waits (at most `timeout_ns`) until the reliable OperatorControl readers have acknowledged.
  void wait_operator_control_acknowledged(std::int64_t timeout_ns);
  void publish_link_stats();
  HmiRxCounters counters() const noexcept;
  const link::LinkMonitor& link() const noexcept { return link_; }
  // The robot's newest LinkStats: its view of the command link (HMI -> robot).
  agent::PeerLinkView robot_link() const noexcept { return robot_link_.view(); }
  peers::PeerTable peers() const { return hello_->peers(); }
  // Undecodable samples per read topic (the counts at close() once closed).
  agent::TopicCounts deserialise_failures() const;
  // Remote participants refused by DDS Security's authentication (the count at close() once
  // closed).
  std::uint64_t unauthenticated_participants() const {
    return dds_ ? dds_->unauthenticated_participants() : final_unauthenticated_;
  }
  // Ends DDS (no listener callbacks after this) and makes the link monitor's summaries exact.
  void close();

 private:
  void on_robot_state(const dds::Received<satyrr::wire::RobotState>& r);
  void on_force_feedback(const dds::Received<satyrr::wire::ForceFeedback>& r);
  void on_passivity_port(const dds::Received<satyrr::wire::PassivityPort>& r);
  void on_link_stats(const dds::Received<satyrr::wire::LinkStats>& r);

  std::uint64_t session_id_;
  link::LinkMonitor link_;
  std::unique_ptr<dds::Participant> dds_;
  // The recording of the hello exchange (null when not recording); outlives the participant.
  std::unique_ptr<recorder::SinkTap<satyrr::hello::ProtocolHelloPubSubType>> hello_tap_;
  std::unique_ptr<agent::HelloExchange> hello_;  // its listener outlives the participant
  agent::TopicCounts final_failures_;
  std::uint64_t final_unauthenticated_ = 0;
  eprosima::fastdds::dds::DataWriter* command_writer_ = nullptr;
  eprosima::fastdds::dds::DataWriter* link_writer_ = nullptr;
  eprosima::fastdds::dds::DataWriter* operator_writer_ = nullptr;
  eprosima::fastdds::dds::DataWriter* hmi_state_writer_ = nullptr;
  std::unique_ptr<dds::ReaderEndpoint<satyrr::wire::RobotStatePubSubType>> state_reader_;
  std::unique_ptr<dds::ReaderEndpoint<satyrr::wire::LinkStatsPubSubType>> link_reader_;
  std::unique_ptr<dds::ReaderEndpoint<satyrr::wire::ForceFeedbackPubSubType>> ff_reader_;
  std::unique_ptr<dds::ReaderEndpoint<satyrr::wire::PassivityPortPubSubType>> port_reader_;
  eprosima::fastdds::dds::DataWriter* port_writer_ = nullptr;

  // Listener threads -> loop.
  LatestSlot<RobotStateSample> state_slot_;
  LatestSlot<ForceFeedbackInput> ff_slot_;
  LatestSlot<passivity::RemotePort> robot_port_slot_;
  // The robot session whose RobotStates are used: ForceFeedback and PassivityPort of any
  // other writer session are dropped (counted).
  std::atomic<std::uint64_t> followed_robot_session_{0};
  std::atomic<std::uint64_t> rejected_feedback_{0};
  // RobotState listener thread (the only writer) -> status thread.
  HmiRxCounters rx_{};
  LatestSlot<HmiRxCounters> rx_slot_;
  // LinkStats listener thread (the only writer) -> status thread.
  agent::PeerLinkTracker robot_link_;

  // Loop thread.
  satyrr::wire::TeleopCommand command_msg_;
  satyrr::wire::HmiState hmi_state_msg_;
  std::atomic<std::uint32_t> command_seq_{0};
  std::uint32_t hmi_state_seq_ = 0;
  satyrr::wire::PassivityPort port_msg_;
  std::uint32_t port_seq_ = 0;
  // Status thread.
  satyrr::wire::LinkStats link_msg_;
  std::uint32_t link_seq_ = 0;
  satyrr::wire::OperatorControl operator_msg_;
  std::uint32_t operator_seq_ = 0;
  // OperatorControl seq last published (status thread), copied into every TeleopCommand as
  // its operator_checkin_count (loop thread).
  std::atomic<std::uint32_t> operator_checkins_{0};

  // The agent's own recording (off: every tap is a null check). One per producer thread.
  recorder::RecordTap<satyrr::wire::TeleopCommandPubSubType> command_tap_;  // loop thread
  recorder::RecordTap<satyrr::wire::HmiStatePubSubType> hmi_state_tap_;     // loop thread
  recorder::RecordTap<satyrr::wire::LinkStatsPubSubType> link_tap_;         // status thread
  recorder::RecordTap<satyrr::wire::OperatorControlPubSubType>
      operator_tap_;  // status (and main) thread
  recorder::RecordTap<satyrr::wire::RobotStatePubSubType> state_rx_tap_;  // listeners:
  recorder::RecordTap<satyrr::wire::LinkStatsPubSubType> link_rx_tap_;
  recorder::RecordTap<satyrr::wire::ForceFeedbackPubSubType> ff_rx_tap_;
  recorder::RecordTap<satyrr::wire::PassivityPortPubSubType> port_rx_tap_;
  recorder::RecordTap<satyrr::wire::PassivityPortPubSubType> port_tap_;  // loop thread
};

}  // namespace satyrr::hmi
