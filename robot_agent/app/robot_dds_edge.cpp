#include "robot_dds_edge.hpp"

#include "satyrr/agent/link_publishing.hpp"
#include "satyrr/robot/safety/authority_rule.hpp"

namespace satyrr::robot {
namespace msg = satyrr::wire;

CommandSample to_command_sample(const dds::Received<msg::TeleopCommand>& r) noexcept {
  return to_command_sample(r.sample, r.writer, r.rx_realtime_ns, r.rx_mono_ns);
}

OperatorSample to_operator_sample(const dds::Received<msg::OperatorControl>& r) noexcept {
  return to_operator_sample(r.sample, r.writer, r.rx_mono_ns);
}

RobotDdsEdge::RobotDdsEdge(const dds::DdsConfig& dds, const link::LinkMonitorConfig& link,
                           std::uint64_t session_id, std::int64_t start_realtime_ns,
                           recorder::AgentRecording* recording)
    : session_id_(session_id),
      authenticated_hmis_(dds.security.enabled),
      link_(link, link::LinkSide::kRobot, session_id) {
  dds_ = std::make_unique<dds::Participant>(dds, "satyrr_robot_agent", 0);
  recorder::Recorder* rec = recording != nullptr ? recording->open(*dds_) : nullptr;
  if (rec != nullptr) {
    state_tap_ = {*rec, dds_->name_of(topics::kRobotState)};
    link_tap_ = {*rec, dds_->name_of(topics::kLinkStats)};
    command_rx_tap_ = {*rec, dds_->name_of(topics::kTeleopCommand)};
    operator_rx_tap_ = {*rec, dds_->name_of(topics::kOperatorControl)};
    link_rx_tap_ = {*rec, dds_->name_of(topics::kLinkStats)};
    ff_tap_ = {*rec, dds_->name_of(topics::kForceFeedback)};
    port_tap_ = {*rec, dds_->name_of(topics::kPassivityPortRobot)};
    port_rx_tap_ = {*rec, dds_->name_of(topics::kPassivityPortHmi)};
  }
  if (rec != nullptr) {
    hello_tap_ = std::make_unique<recorder::SinkTap<satyrr::hello::ProtocolHelloPubSubType>>(
        *rec, dds_->name_of(topics::kHello));
  }
  hello_ = std::make_unique<agent::HelloExchange>(*dds_, peers::kRoleRobot, peers::kRoleHmi,
                                                  session_id, start_realtime_ns, hello_tap_.get());
  state_writer_ = dds_->writer<msg::RobotStatePubSubType>(topics::kRobotState);
  link_writer_ = dds_->writer<msg::LinkStatsPubSubType>(topics::kLinkStats);
  ff_writer_ = dds_->writer<msg::ForceFeedbackPubSubType>(topics::kForceFeedback);
  port_writer_ = dds_->writer<msg::PassivityPortPubSubType>(topics::kPassivityPortRobot);
  commands_ = std::make_unique<dds::ReaderEndpoint<msg::TeleopCommandPubSubType>>(
      *dds_, topics::kTeleopCommand, [this](const auto& r) { on_command(r); });
  operator_ = std::make_unique<dds::ReaderEndpoint<msg::OperatorControlPubSubType>>(
      *dds_, topics::kOperatorControl, [this](const auto& r) { on_operator(r); });
  peer_link_ = std::make_unique<dds::ReaderEndpoint<msg::LinkStatsPubSubType>>(
      *dds_, topics::kLinkStats, [this](const auto& r) { on_link_stats(r); });
  peer_port_ = std::make_unique<dds::ReaderEndpoint<msg::PassivityPortPubSubType>>(
      *dds_, topics::kPassivityPortHmi, [this](const auto& r) { on_passivity_port(r); });
}

// Listener thread: the HMI's port of the passivity network (its own topic per direction: an
// agent never reads its own samples, whose intraprocess delivery would run on the loop thread).
void RobotDdsEdge::on_passivity_port(const dds::Received<msg::PassivityPort>& r) {
  port_rx_tap_.record(r.sample, r.rx_realtime_ns, r.source_realtime_ns);
  agent::PeerPortReport report;
  if (to_hmi_port_report(r.sample, r.rx_mono_ns, report)) hmi_port_slot_.write(report);
}

// Loop thread. The estimate as the body force along +x (robot_wire_convert).
void RobotDdsEdge::publish_force_feedback(bool valid, double body_force_n,
                                          std::int64_t sample_realtime_ns) {
  fill_force_feedback(valid, body_force_n, ff_msg_);
  agent::stamp_header(ff_msg_.header(), session_id_, ff_seq_);
  ff_msg_.header().sample_stamp_realtime_ns(sample_realtime_ns);
  ff_writer_->write(&ff_msg_);
  const std::int64_t sent = ff_msg_.header().send_stamp_realtime_ns();
  ff_tap_.record(ff_msg_, sent, sent);
}

void RobotDdsEdge::publish_port(const agent::PortSample& s, const passivity::PortEnergies& e,
                                std::int64_t sample_realtime_ns) {
  fill_robot_port(s, e, port_msg_);
  agent::stamp_header(port_msg_.header(), session_id_, port_seq_);
  port_msg_.header().sample_stamp_realtime_ns(sample_realtime_ns);
  port_writer_->write(&port_msg_);
  const std::int64_t sent = port_msg_.header().send_stamp_realtime_ns();
  port_tap_.record(port_msg_, sent, sent);
}

RobotDdsEdge::~RobotDdsEdge() { close(); }

void RobotDdsEdge::close() {
  if (!dds_) return;
  final_failures_ = dds_->deserialise_failures();
  final_unauthenticated_ = dds_->unauthenticated_participants();
  dds_.reset();  // the readers go before their listeners (owned by the endpoints)
  link_.refresh_summaries();
}

// Listener thread: authority, then count at arrival, then hand the newest sample to the loop.
// Every "who may" here is safety/authority_rule.hpp's, the rule the supervisor and the loop's
// OperatorAuthority apply too.
void RobotDdsEdge::on_command(const dds::Received<msg::TeleopCommand>& r) {
  command_rx_tap_.record(r.sample, r.rx_realtime_ns,
                         r.source_realtime_ns);  // as taken, rejected ones too
  const CommandSample s = to_command_sample(r);
  // The controlling session's id from another writer: rejected before the link monitor or
  // the slot see it, so it can neither displace the real HMI's sample nor advance the
  // session's highest seq (which would make the real commands "replayed").
  safety::ControlBinding control{};
  control_slot_.read(control);
  if (safety::command_origin(control, s.session_id, s.writer) ==
      safety::CommandOrigin::kForeignWriter) {
    rejected_foreign_writer_.fetch_add(1, std::memory_order_relaxed);
    return;
  }
  const link::ArrivalVerdict v = link_.rx().on_arrival(
      {s.session_id, s.seq, s.sample_stamp_realtime_ns, s.send_stamp_realtime_ns,
       s.receive_stamp_realtime_ns, s.receive_mono_ns, s.writer});
  if (v == link::ArrivalVerdict::kUseNewSession) {
    rx_session_.store(s.session_id, std::memory_order_relaxed);
    rx_unique_.store(0, std::memory_order_relaxed);
    rx_first_seq_.store(s.seq, std::memory_order_relaxed);
    stream_slot_.write({s.session_id, s.writer});
  }
  if (v == link::ArrivalVerdict::kLate) rx_unique_.fetch_add(1, std::memory_order_relaxed);
  // Another session's commands are counted by the monitor (foreign_session) and never
  // reach the loop, so they cannot crowd out the controlling session's stream; once the
  // controlling session has been silent for link.session_silence_s the monitor adopts the
  // new one, and the supervisor passes control only after its own session timeout. Another
  // writer of the followed session (foreign_writer) and a seq jump beyond the stream's rate
  // (implausible_seq) are counted and dropped the same way.
  if (!link::should_use(v)) return;
  rx_highest_seq_.store(s.seq, std::memory_order_relaxed);
  rx_unique_.fetch_add(1, std::memory_order_relaxed);
  command_slot_.write(s);
}

// Sorted per writer (safety::OperatorIntake); the slots are written before the loop reads
// them in the opposite order (read_inputs), so a reset never arrives ahead of its sample.
// The controlling participant's samples (while nobody controls: the participant of the
// command stream the monitor follows, whose enable may start balancing) go to the loop; one
// of the command stream's session is also its e-stop check-in: only its arrival time goes to
// the loop (the supervisor judges it), another session's samples never refresh it.
void RobotDdsEdge::on_operator(const dds::Received<msg::OperatorControl>& r) {
  operator_rx_tap_.record(r.sample, r.rx_realtime_ns, r.source_realtime_ns);
  const OperatorSample s = to_operator_sample(r);
  safety::ControlBinding control{};
  safety::ControlBinding stream{};
  control_slot_.read(control);
  stream_slot_.read(stream);
  const safety::OperatorVerdict v = intake_.on_arrival(
      {s.session_id, s.writer, s.estop, s.estop_reset_count, s.session_ended, s.receive_mono_ns},
      control);
  operator_rx_.fetch_add(1, std::memory_order_relaxed);
  const bool from_control =
      safety::from_control_participant(control, stream, s.session_id, s.writer);
  if (from_control) operator_slot_.write(s);
  if (from_control && s.session_id != 0 &&
      s.session_id == rx_session_.load(std::memory_order_relaxed)) {
    checkin_slot_.write(OperatorCheckin{s.session_id, r.rx_mono_ns});
  }
  if (v.estop_assertion) assertion_slot_.write(s);
  if (v.reset_request) reset_slot_.write(s);
  if (v.rejected) rejected_operator_.fetch_add(1, std::memory_order_relaxed);
}

// The HMI's offset estimate (robot - hmi) gives our one-way latency when the clocks are not
// declared synchronised; only the controlling session's participant may set it (a forged
// offset would fake the latency the supervisor judges).
void RobotDdsEdge::on_link_stats(const dds::Received<msg::LinkStats>& r) {
  if (r.sample.side() != msg::LINK_SIDE_HMI) return;  // our own come back: recorded as written
  link_rx_tap_.record(r.sample, r.rx_realtime_ns, r.source_realtime_ns);
  safety::ControlBinding control{};
  safety::ControlBinding stream{};
  control_slot_.read(control);
  stream_slot_.read(stream);
  if (!safety::link_stats_accepted(control, stream, r.sample.header().session_id(), r.writer)) {
    rejected_link_stats_.fetch_add(1, std::memory_order_relaxed);
    return;
  }
  link_.adopt_peer_clock_offset(r.sample.clock_offset_valid(), r.sample.clock_offset_ms());
  hmi_link_.on_link_stats(r.sample, r.rx_mono_ns);
}

void RobotDdsEdge::set_control(const safety::ControlBinding& control) noexcept {
  if (control == control_written_) return;
  control_written_ = control;
  control_slot_.write(control);
}

void RobotDdsEdge::read_inputs(std::int64_t now_mono_ns, RobotLoopInputs& in) noexcept {
  const std::uint64_t writes = command_slot_.read(in.command);
  in.command_present = command_present_ = writes > 0;
  if (in.command_present) {
    link_.rx().on_use(writes, in.command.receive_mono_ns, now_mono_ns);
    if (in.command.seq != last_command_.seq || in.command.session_id != last_command_.session_id) {
      commands_used_.fetch_add(1, std::memory_order_relaxed);
    }
    last_command_ = in.command;
  }
  in.link = link_.snapshot();
  // Reset requests first, the controller's sample last (the listener writes them the other
  // way round). A read that found nothing new (0) keeps the previous values.
  OperatorSample op{};
  if (const std::uint64_t n = reset_slot_.read(op); n > 0) {
    in.reset_requests = n;
    in.reset_request = op;
  }
  if (const std::uint64_t n = assertion_slot_.read(op); n > 0) {
    in.estop_assertions = n;
    in.estop_assertion = op;
  }
  if (operator_slot_.read(op) > 0) {
    in.operator_present = true;
    in.operator_sample = op;
  }
  in.checkin_present = checkin_slot_.read(in.checkin) > 0;
  in.authenticated_hmis = authenticated_hmis_;
  in.no_compatible_hmi = hello_->only_incompatible_watched();
}

agent::TopicCounts RobotDdsEdge::deserialise_failures() const {
  return dds_ ? dds_->deserialise_failures() : final_failures_;
}

void RobotDdsEdge::publish_state(const RobotStepOutput& out, const RobotTelemetry& t,
                                 std::uint64_t loop_overruns) {
  auto& echo = state_msg_.echo();
  echo.valid(command_present_ &&
             last_command_.session_id == rx_session_.load(std::memory_order_relaxed));
  echo.session_id(last_command_.session_id);
  echo.seq(last_command_.seq);
  echo.send_stamp_realtime_ns(last_command_.send_stamp_realtime_ns);
  echo.receive_stamp_realtime_ns(last_command_.receive_stamp_realtime_ns);
  state_msg_.cmd_received_count(rx_unique_.load(std::memory_order_relaxed));
  state_msg_.cmd_first_seq(rx_first_seq_.load(std::memory_order_relaxed));
  state_msg_.cmd_highest_seq(rx_highest_seq_.load(std::memory_order_relaxed));
  fill_robot_state(out, state_msg_);  // motors_damped too (as t.motors_damped)
  state_msg_.rejected_foreign_commands(static_cast<std::uint32_t>(t.rejected_foreign_commands));
  state_msg_.device_fault_flags(t.device_faults);
  state_msg_.loop_overruns(static_cast<std::uint32_t>(loop_overruns));
  state_msg_.rejected_foreign_writer(static_cast<std::uint32_t>(t.rejected_foreign_writer));
  state_msg_.rejected_implausible_seq(static_cast<std::uint32_t>(t.rejected_implausible_seq));
  state_msg_.rejected_operator_control(static_cast<std::uint32_t>(t.rejected_operator_control));
  state_msg_.rejected_link_stats(static_cast<std::uint32_t>(t.rejected_link_stats));
  agent::stamp_header(state_msg_.header(), session_id_, state_seq_);
  state_writer_->write(&state_msg_);
  const std::int64_t sent = state_msg_.header().send_stamp_realtime_ns();
  state_tap_.record(state_msg_, sent, sent);
}

void RobotDdsEdge::publish_link_stats() {
  agent::publish_link_stats(link_, commands_->listener().deadline_missed(),
                            commands_->listener().liveliness_lost(), session_id_, link_seq_,
                            link_msg_, *link_writer_);
  const std::int64_t sent = link_msg_.header().send_stamp_realtime_ns();
  link_tap_.record(link_msg_, sent, sent);
}

CommandCounts RobotDdsEdge::command_counts() const {
  return {rx_session_.load(std::memory_order_relaxed), rx_unique_.load(std::memory_order_relaxed),
          rx_first_seq_.load(std::memory_order_relaxed),
          rx_highest_seq_.load(std::memory_order_relaxed),
          commands_used_.load(std::memory_order_relaxed)};
}

}  // namespace satyrr::robot
