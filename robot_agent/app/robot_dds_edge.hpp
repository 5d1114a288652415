#pragma once
// The robot agent's DDS edge, the one place that sees the IDL types (converted by
// robot_wire_convert, which the experiment harness shares):
//   listener threads: each TeleopCommand, OperatorControl and LinkStats sample arrives as a
//     dds::Received (sample, writer, reception stamps). Authority first (issue 14, without DDS
//     Security): the loop hands the edge the supervisor's control binding (set_control); a
//     command with the controlling session's id from another writer is rejected before
//     anything else sees it (rejected_foreign_writer), then the link monitor judges the
//     stream (session, writer, sequence plausibility) and counts; only its verdict "use"
//     reaches the loop's LatestSlot as a CommandSample. OperatorControl is sorted per writer
//     by safety::OperatorIntake into the controlling participant's samples, e-stop
//     assertions (anyone's) and explicit reset requests, each its own slot, so no other
//     writer can displace the controller's sample or an assertion; a sample of the command
//     stream's session that the intake accepts is also its e-stop check-in (its arrival time,
//     OperatorCheckin). The HMI's LinkStats give the monitor the clock offset only from the
//     controlling session's participant (or, while nobody controls, the participant of the
//     command stream the monitor follows); they also give the status line and summary the HMI's
//     view of the state link.
//   loop thread: read_inputs() hands RobotLoop the newest samples and the link snapshot
//     (counting the use); publish_state() writes RobotState after each step.
//   status thread: publish_link_stats(); command_counts(), link(), peers() and
//     deserialise_failures() for the status line and the summary.
//   hello topic (agent::HelloExchange): the robot announces itself and reads the peers'; the
//     loop gets "only incompatible HMIs seen" (RobotLoopInputs::no_compatible_hmi).
#include <satyrr_msgs/ForceFeedbackPubSubTypes.h>
#include <satyrr_msgs/LinkStatsPubSubTypes.h>
#include <satyrr_msgs/OperatorControlPubSubTypes.h>
#include <satyrr_msgs/PassivityPortPubSubTypes.h>
#include <satyrr_msgs/RobotStatePubSubTypes.h>
#include <satyrr_msgs/TeleopCommandPubSubTypes.h>

#include <atomic>
#include <cstdint>
#include <memory>
#include <satyrr_msgs/wire.hpp>

#include "robot_telemetry.hpp"
#include "robot_wire_convert.hpp"
#include "satyrr/agent/hello_exchange.hpp"
#include "satyrr/agent/link_publishing.hpp"
#include "satyrr/agent/passivity_wire.hpp"
#include "satyrr/agent/wire_report.hpp"
#include "satyrr/common/latest_slot.hpp"
#include "satyrr/dds/participant.hpp"
#include "satyrr/dds/reader_endpoint.hpp"
#include "satyrr/link/link_monitor.hpp"
#include "satyrr/recorder/agent_recording.hpp"
#include "satyrr/recorder/record_tap.hpp"
#include "satyrr/recorder/sink_tap.hpp"
#include "satyrr/robot/loop/command_sample.hpp"
#include "satyrr/robot/loop/robot_loop.hpp"
#include "satyrr/robot/safety/control_binding.hpp"
#include "satyrr/robot/safety/operator_intake.hpp"
#include "satyrr/topics/topic_table.hpp"

namespace satyrr::robot {

// A received sample as the loop's plain struct, once per sample (robot_wire_convert with the
// sample's writer and reception stamps).
CommandSample to_command_sample(const dds::Received<satyrr::wire::TeleopCommand>& r) noexcept;
OperatorSample to_operator_sample(const dds::Received<satyrr::wire::OperatorControl>& r) noexcept;

// TeleopCommand counters of the session in use (RobotState and the exit summary).
struct CommandCounts {
  std::uint64_t session_id = 0;
  std::uint32_t received_unique = 0;  // distinct commands of the session (late ones included)
  std::uint32_t first_seq = 0;
  std::uint32_t highest_seq = 0;
  std::uint64_t used_by_loop = 0;  // distinct commands the loop stepped with
};

class RobotDdsEdge {
 public:
  // Setup only (throws like dds::Participant). With `recording` (the agent's own, or null)
  // every sample this edge writes or takes goes into it too (recorder::RecordTap, one per
  // topic and thread); the caller starts it after this.
  RobotDdsEdge(const dds::DdsConfig& dds, const link::LinkMonitorConfig& link,
               std::uint64_t session_id, std::int64_t start_realtime_ns,
               recorder::AgentRecording* recording = nullptr);
  ~RobotDdsEdge();
  RobotDdsEdge(const RobotDdsEdge&) = delete;
  RobotDdsEdge& operator=(const RobotDdsEdge&) = delete;

  // Setup, before the loop runs: the robot's limits every RobotState carries (the HMI maps
  // its operator's input into them).
  void set_limits(const control::ReferenceConfig& reference) noexcept {
    fill_robot_limits(reference, state_msg_);
  }

  // Loop thread, once per step: the newest command (counted as used by the link monitor at
  // `now_mono_ns`), the newest operator sample and the link snapshot.
  void read_inputs(std::int64_t now_mono_ns, RobotLoopInputs& in) noexcept;
  // Loop thread, after each step: RobotState (best effort, keep-last 1: does not block).
  void publish_state(const RobotStepOutput& out, const RobotTelemetry& t,
                     std::uint64_t loop_overruns);
  // Loop thread, paced (force_feedback.rate_hz): the disturbance estimate on ForceFeedback
  // (sample stamp: the step's device reading, `sample_realtime_ns`) and the robot's port of
  // the passivity network on PassivityPort. Best effort, keep-last 1: does not block.
  void publish_force_feedback(bool valid, double body_force_n, std::int64_t sample_realtime_ns);
  void publish_port(const agent::PortSample& s, const passivity::PortEnergies& e,
                    std::int64_t sample_realtime_ns);
  // Loop thread: the HMI's newest PassivityPort (false: none since the last call).
  bool read_hmi_port(agent::PeerPortReport& r) noexcept { return hmi_port_slot_.read(r) > 0; }
  // Loop thread, after each step: the supervisor's control binding for the listeners.
  void set_control(const safety::ControlBinding& control) noexcept;

  // Any thread: rejections at the edge (totals).
  std::uint64_t rejected_foreign_writer() const {
    return rejected_foreign_writer_.load(std::memory_order_relaxed);
  }
  std::uint64_t rejected_operator_control() const {
    return rejected_operator_.load(std::memory_order_relaxed);
  }
  std::uint64_t rejected_link_stats() const {
    return rejected_link_stats_.load(std::memory_order_relaxed);
  }

  // Status thread.
  void publish_link_stats();
  CommandCounts command_counts() const;
  std::uint64_t operator_controls_received() const {
    return operator_rx_.load(std::memory_order_relaxed);
  }
  const link::LinkMonitor& link() const { return link_; }
  // The HMI's newest LinkStats: its view of the state link (robot -> HMI).
  agent::PeerLinkView hmi_link() const noexcept { return hmi_link_.view(); }
  peers::PeerTable peers() const { return hello_->peers(); }
  // Undecodable samples per read topic (the counts at close() once closed).
  agent::TopicCounts deserialise_failures() const;
  // Remote participants refused by DDS Security's authentication (the count at close() once
  // closed).
  std::uint64_t unauthenticated_participants() const {
    return dds_ ? dds_->unauthenticated_participants() : final_unauthenticated_;
  }
  // Shutdown: the participant goes, so no listener callback comes after this, and the
  // monitor's summaries are made exact.
  void close();

 private:
  void on_command(const dds::Received<satyrr::wire::TeleopCommand>& r);
  void on_operator(const dds::Received<satyrr::wire::OperatorControl>& r);
  void on_link_stats(const dds::Received<satyrr::wire::LinkStats>& r);
  void on_passivity_port(const dds::Received<satyrr::wire::PassivityPort>& r);

  const std::uint64_t session_id_;
  const bool authenticated_hmis_;  // DDS Security on: every HMI writer is an HMI identity
  link::LinkMonitor link_;
  std::unique_ptr<dds::Participant> dds_;
  // The recording of the hello exchange (null when not recording); outlives the participant.
  std::unique_ptr<recorder::SinkTap<satyrr::hello::ProtocolHelloPubSubType>> hello_tap_;
  std::unique_ptr<agent::HelloExchange> hello_;  // its listener outlives the participant
  agent::TopicCounts final_failures_;
  std::uint64_t final_unauthenticated_ = 0;
  eprosima::fastdds::dds::DataWriter* state_writer_ = nullptr;
  eprosima::fastdds::dds::DataWriter* link_writer_ = nullptr;
  eprosima::fastdds::dds::DataWriter* ff_writer_ = nullptr;
  eprosima::fastdds::dds::DataWriter* port_writer_ = nullptr;
  std::unique_ptr<dds::ReaderEndpoint<satyrr::wire::TeleopCommandPubSubType>> commands_;
  std::unique_ptr<dds::ReaderEndpoint<satyrr::wire::OperatorControlPubSubType>> operator_;
  std::unique_ptr<dds::ReaderEndpoint<satyrr::wire::LinkStatsPubSubType>> peer_link_;
  std::unique_ptr<dds::ReaderEndpoint<satyrr::wire::PassivityPortPubSubType>> peer_port_;

  // Listener threads -> loop.
  LatestSlot<CommandSample> command_slot_;
  LatestSlot<OperatorSample> operator_slot_;         // the controlling participant's
  LatestSlot<OperatorSample> assertion_slot_;        // e-stop assertions, anyone's
  LatestSlot<OperatorSample> reset_slot_;            // explicit reset requests
  LatestSlot<OperatorCheckin> checkin_slot_;         // the command stream's session's arrivals
  LatestSlot<agent::PeerPortReport> hmi_port_slot_;  // the HMI's PassivityPort
  std::atomic<std::uint64_t> operator_rx_{0};
  LatestSlot<safety::ControlBinding> stream_slot_;  // the command stream the monitor follows
  safety::OperatorIntake intake_;                   // OperatorControl listener thread only
  std::atomic<std::uint64_t> rejected_foreign_writer_{0};
  std::atomic<std::uint64_t> rejected_operator_{0};
  std::atomic<std::uint64_t> rejected_link_stats_{0};
  // Loop -> listeners.
  LatestSlot<safety::ControlBinding> control_slot_;
  // HMI LinkStats listener thread (the only writer) -> status thread.
  agent::PeerLinkTracker hmi_link_;
  std::atomic<std::uint64_t> rx_session_{0};
  std::atomic<std::uint32_t> rx_unique_{0};
  std::atomic<std::uint32_t> rx_first_seq_{0};
  std::atomic<std::uint32_t> rx_highest_seq_{0};

  // Loop thread.
  bool command_present_ = false;
  CommandSample last_command_{};
  safety::ControlBinding control_written_{};
  std::atomic<std::uint64_t> commands_used_{0};
  satyrr::wire::RobotState state_msg_;
  std::uint32_t state_seq_ = 0;
  satyrr::wire::ForceFeedback ff_msg_;
  std::uint32_t ff_seq_ = 0;
  satyrr::wire::PassivityPort port_msg_;
  std::uint32_t port_seq_ = 0;

  // Status thread.
  satyrr::wire::LinkStats link_msg_;
  std::uint32_t link_seq_ = 0;

  // The agent's own recording (off: every tap is a null check). One per producer thread.
  recorder::RecordTap<satyrr::wire::RobotStatePubSubType> state_tap_;          // loop thread
  recorder::RecordTap<satyrr::wire::LinkStatsPubSubType> link_tap_;            // status thread
  recorder::RecordTap<satyrr::wire::TeleopCommandPubSubType> command_rx_tap_;  // listeners:
  recorder::RecordTap<satyrr::wire::OperatorControlPubSubType> operator_rx_tap_;
  recorder::RecordTap<satyrr::wire::LinkStatsPubSubType> link_rx_tap_;
  recorder::RecordTap<satyrr::wire::PassivityPortPubSubType> port_rx_tap_;
  recorder::RecordTap<satyrr::wire::ForceFeedbackPubSubType> ff_tap_;    // loop thread
  recorder::RecordTap<satyrr::wire::PassivityPortPubSubType> port_tap_;  // loop thread
};

}  // namespace satyrr::robot
