#include "hmi_dds_edge.hpp"

#include "hmi_wire_convert.hpp"
#include "satyrr/agent/link_publishing.hpp"

namespace satyrr::hmi {
namespace msg = satyrr::wire;

namespace {

// The HMI's enums carry the IDL's numeric values: converted by a cast, never by a switch.
template <typename A, typename B>
constexpr bool same_value(A a, B b) {
  return static_cast<std::uint32_t>(a) == static_cast<std::uint32_t>(b);
}
static_assert(same_value(TeleopMode::kStop, msg::COMMAND_MODE_STOP));
static_assert(same_value(TeleopMode::kVelocity, msg::COMMAND_MODE_VELOCITY));
static_assert(same_value(TeleopMode::kAcceleration, msg::COMMAND_MODE_ACCELERATION));
static_assert(same_value(InputSource::kTorso, msg::INPUT_SOURCE_TORSO));
static_assert(same_value(InputSource::kForcePlate, msg::INPUT_SOURCE_FORCE_PLATE));
static_assert(same_value(InputSource::kJoystick, msg::INPUT_SOURCE_JOYSTICK));
static_assert(same_value(StopReason::kNone, msg::HMI_STOP_NONE));
static_assert(same_value(StopReason::kNobodyOnPlate, msg::HMI_STOP_NOBODY_ON_PLATE));
static_assert(same_value(StopReason::kDeviceFault, msg::HMI_STOP_DEVICE_FAULT));
static_assert(same_value(StopReason::kKinematicsFault, msg::HMI_STOP_KINEMATICS_FAULT));
static_assert(same_value(StopReason::kJoystickDisconnected, msg::HMI_STOP_JOYSTICK_DISCONNECTED));
static_assert(same_value(StopReason::kLinkDown, msg::HMI_STOP_LINK_DOWN));

ForceFeedbackInput to_input(const msg::ForceFeedback& m, std::int64_t rx_mono_ns) {
  ForceFeedbackInput f;
  f.present = true;
  f.valid = m.valid();
  f.receive_stamp_mono_ns = rx_mono_ns;
  f.sample_stamp_realtime_ns = m.header().sample_stamp_realtime_ns();
  for (std::size_t i = 0; i < 3; ++i) {
    f.force_n[i] = m.force_n()[i];
    f.torque_nm[i] = m.torque_nm()[i];
  }
  return f;
}

}  // namespace

HmiDdsEdge::HmiDdsEdge(const dds::DdsConfig& dds, const link::LinkMonitorConfig& link,
                       const agent::AgentIdentity& id, recorder::AgentRecording* recording)
    : session_id_(id.session_id), link_(link, link::LinkSide::kHmi, id.session_id) {
  dds_ = std::make_unique<dds::Participant>(dds, "satyrr_hmi_agent", 1);
  auto& p = *dds_;
  recorder::Recorder* rec = recording != nullptr ? recording->open(p) : nullptr;
  if (rec != nullptr) {
    command_tap_ = {*rec, p.name_of(topics::kTeleopCommand)};
    hmi_state_tap_ = {*rec, p.name_of(topics::kHmiState)};
    link_tap_ = {*rec, p.name_of(topics::kLinkStats)};
    operator_tap_ = {*rec, p.name_of(topics::kOperatorControl)};
    state_rx_tap_ = {*rec, p.name_of(topics::kRobotState)};
    link_rx_tap_ = {*rec, p.name_of(topics::kLinkStats)};
    ff_rx_tap_ = {*rec, p.name_of(topics::kForceFeedback)};
    port_tap_ = {*rec, p.name_of(topics::kPassivityPortHmi)};
    port_rx_tap_ = {*rec, p.name_of(topics::kPassivityPortRobot)};
  }
  if (rec != nullptr) {
    hello_tap_ = std::make_unique<recorder::SinkTap<satyrr::hello::ProtocolHelloPubSubType>>(
        *rec, p.name_of(topics::kHello));
  }
  hello_ = std::make_unique<agent::HelloExchange>(
      p, peers::kRoleHmi, peers::kRoleRobot, id.session_id, id.start_realtime_ns, hello_tap_.get());
  command_writer_ = p.writer<msg::TeleopCommandPubSubType>(topics::kTeleopCommand);
  link_writer_ = p.writer<msg::LinkStatsPubSubType>(topics::kLinkStats);
  operator_writer_ = p.writer<msg::OperatorControlPubSubType>(topics::kOperatorControl);
  hmi_state_writer_ = p.writer<msg::HmiStatePubSubType>(topics::kHmiState);
  state_reader_ = std::make_unique<dds::ReaderEndpoint<msg::RobotStatePubSubType>>(
      p, topics::kRobotState, [this](const auto& r) { on_robot_state(r); });
  // The robot's LinkStats: its view of the command link, for the status line and the summary.
  link_reader_ = std::make_unique<dds::ReaderEndpoint<msg::LinkStatsPubSubType>>(
      p, topics::kLinkStats, [this](const auto& r) { on_link_stats(r); });
  ff_reader_ = std::make_unique<dds::ReaderEndpoint<msg::ForceFeedbackPubSubType>>(
      p, topics::kForceFeedback, [this](const auto& r) { on_force_feedback(r); });
  port_writer_ = p.writer<msg::PassivityPortPubSubType>(topics::kPassivityPortHmi);
  port_reader_ = std::make_unique<dds::ReaderEndpoint<msg::PassivityPortPubSubType>>(
      p, topics::kPassivityPortRobot, [this](const auto& r) { on_passivity_port(r); });
}

// DDS listener thread: the robot's port of the passivity network (one topic per direction).
void HmiDdsEdge::on_passivity_port(const dds::Received<msg::PassivityPort>& r) {
  port_rx_tap_.record(r.sample, r.rx_realtime_ns, r.source_realtime_ns);
  if (r.sample.side() != msg::PASSIVITY_PORT_ROBOT) return;
  if (r.sample.header().session_id() != followed_robot_session_.load(std::memory_order_relaxed)) {
    rejected_feedback_.fetch_add(1, std::memory_order_relaxed);
    return;
  }
  robot_port_slot_.write({true, r.sample.header().session_id(), r.sample.energy_in_j()});
}

void HmiDdsEdge::publish_port(const HmiLoopOutput& out, std::int64_t sample_realtime_ns) noexcept {
  const HmiStepOutput& o = out.pipeline;
  agent::PortSample s;
  s.valid = o.feedback_ramp > 0.0;
  s.effort_n = o.feedback_force_n;
  s.flow_mps = o.port_flow_mps;
  s.feedback_sample_stamp_realtime_ns = o.feedback_sample_stamp_realtime_ns;
  s.feedback_scaled_n = o.feedback_scaled_n;
  agent::fill_passivity_port(msg::PASSIVITY_PORT_HMI, s, o.port, port_msg_);
  agent::stamp_header(port_msg_.header(), session_id_, port_seq_);
  port_msg_.header().sample_stamp_realtime_ns(sample_realtime_ns);
  port_writer_->write(&port_msg_);
  const std::int64_t sent = port_msg_.header().send_stamp_realtime_ns();
  port_tap_.record(port_msg_, sent, sent);
}

HmiDdsEdge::~HmiDdsEdge() { dds_.reset(); }  // the readers' listeners outlive the readers

// DDS listener thread: count at arrival, hand the newest sample to the loop.
void HmiDdsEdge::on_robot_state(const dds::Received<msg::RobotState>& r) {
  state_rx_tap_.record(r.sample, r.rx_realtime_ns, r.source_realtime_ns);  // as taken
  const auto& m = r.sample;
  const auto& h = m.header();
  const link::ArrivalVerdict v =
      link_.rx().on_arrival({h.session_id(), h.seq(), h.sample_stamp_realtime_ns(),
                             h.send_stamp_realtime_ns(), r.rx_realtime_ns, r.rx_mono_ns, r.writer});
  if (!link::should_use(v)) return;
  if (v == link::ArrivalVerdict::kUseNewSession) ++rx_.robot_sessions_seen;
  ++rx_.robot_states;
  rx_.robot_session_id = h.session_id();
  followed_robot_session_.store(h.session_id(), std::memory_order_relaxed);
  state_slot_.write(to_robot_state_sample(m, r.rx_mono_ns));

  const auto& e = m.echo();
  const bool our_echo = e.valid() && e.session_id() == session_id_;
  if (our_echo) {
    rx_.robot_received_unique = m.cmd_received_count();
    rx_.robot_first_seq = m.cmd_first_seq();
    rx_.robot_highest_seq = m.cmd_highest_seq();
    rx_.last_echoed_seq = e.seq();
  }
  rx_slot_.write(rx_);
  if (!our_echo) return;
  // t1 our send, t2 robot receive, t3 robot send, t4 our receive.
  link_.on_echo(e.session_id(), e.seq(),
                {e.send_stamp_realtime_ns(), e.receive_stamp_realtime_ns(),
                 h.send_stamp_realtime_ns(), r.rx_realtime_ns},
                r.rx_mono_ns);
}

void HmiDdsEdge::on_force_feedback(const dds::Received<msg::ForceFeedback>& r) {
  ff_rx_tap_.record(r.sample, r.rx_realtime_ns,
                    r.source_realtime_ns);  // recorded as received, then judged
  if (r.sample.header().session_id() != followed_robot_session_.load(std::memory_order_relaxed)) {
    rejected_feedback_.fetch_add(1, std::memory_order_relaxed);
    return;
  }
  ff_slot_.write(to_input(r.sample, r.rx_mono_ns));
}

// DDS listener thread: the robot's LinkStats (our own come back too: skipped by side).
void HmiDdsEdge::on_link_stats(const dds::Received<msg::LinkStats>& r) {
  if (r.sample.side() != msg::LINK_SIDE_ROBOT) return;  // our own: recorded as written
  link_rx_tap_.record(r.sample, r.rx_realtime_ns, r.source_realtime_ns);
  robot_link_.on_link_stats(r.sample, r.rx_mono_ns);
}

// Loop thread.
void HmiDdsEdge::read_inputs(std::int64_t now_mono_ns, HmiLoopInput& in) noexcept {
  in.robot_samples = state_slot_.read(in.robot);
  if (in.robot_samples > 0)
    link_.rx().on_use(in.robot_samples, in.robot.receive_mono_ns, now_mono_ns);
  ff_slot_.read(in.force_feedback);
  robot_port_slot_.read(in.robot_port);
}

void HmiDdsEdge::publish_command(const HmiLoopOutput& out, std::int64_t now_realtime_ns) noexcept {
  to_msg(out, command_msg_);
  auto& h = command_msg_.header();
  h.session_id(session_id_);
  h.seq(command_seq_.load(std::memory_order_relaxed) + 1);
  h.sample_stamp_realtime_ns(out.sample_stamp_realtime_ns);
  h.send_stamp_realtime_ns(now_realtime_ns);
  // The supervising (status) thread's check-in count: advances only while it runs.
  command_msg_.operator_checkin_count(operator_checkins_.load(std::memory_order_relaxed));
  command_writer_->write(&command_msg_);
  command_seq_.store(h.seq(), std::memory_order_relaxed);
  command_tap_.record(command_msg_, now_realtime_ns, now_realtime_ns);
}

void HmiDdsEdge::publish_hmi_state(const HmiLoopOutput& out, bool estop,
                                   std::int64_t now_realtime_ns) noexcept {
  auto& m = hmi_state_msg_;
  to_msg(out, estop, m);
  auto& h = m.header();
  h.session_id(session_id_);
  h.seq(++hmi_state_seq_);
  const std::int64_t sampled = out.pipeline.sample_stamp_realtime_ns;
  h.sample_stamp_realtime_ns(sampled != 0 ? sampled : now_realtime_ns);
  h.send_stamp_realtime_ns(now_realtime_ns);
  hmi_state_writer_->write(&m);
  hmi_state_tap_.record(m, now_realtime_ns, now_realtime_ns);
}

// Status thread.
void HmiDdsEdge::publish_operator_control(bool estop, std::uint32_t estop_reset_count,
                                          std::uint32_t enable_count, bool session_ended) {
  operator_msg_.estop(estop);
  operator_msg_.estop_reset_count(estop_reset_count);
  operator_msg_.enable_count(enable_count);
  operator_msg_.session_ended(session_ended);
  agent::stamp_header(operator_msg_.header(), session_id_, operator_seq_);
  operator_writer_->write(&operator_msg_);
  operator_checkins_.store(operator_msg_.header().seq(), std::memory_order_relaxed);
  const std::int64_t sent = operator_msg_.header().send_stamp_realtime_ns();
  operator_tap_.record(operator_msg_, sent, sent);
}

void HmiDdsEdge::wait_operator_control_acknowledged(std::int64_t timeout_ns) {
  operator_writer_->wait_for_acknowledgments(
      eprosima::fastrtps::Duration_t(static_cast<std::int32_t>(timeout_ns / 1'000'000'000),
                                     static_cast<std::uint32_t>(timeout_ns % 1'000'000'000)));
}

void HmiDdsEdge::publish_link_stats() {
  const auto& l = state_reader_->listener();
  agent::publish_link_stats(link_, l.deadline_missed(), l.liveliness_lost(), session_id_, link_seq_,
                            link_msg_, *link_writer_);
  const std::int64_t sent = link_msg_.header().send_stamp_realtime_ns();
  link_tap_.record(link_msg_, sent, sent);
}

HmiRxCounters HmiDdsEdge::counters() const noexcept {
  HmiRxCounters c;
  rx_slot_.read(c);
  return c;
}

agent::TopicCounts HmiDdsEdge::deserialise_failures() const {
  return dds_ ? dds_->deserialise_failures() : final_failures_;
}

void HmiDdsEdge::close() {
  if (dds_) {
    final_failures_ = dds_->deserialise_failures();
    final_unauthenticated_ = dds_->unauthenticated_participants();
  }
  dds_.reset();
  link_.refresh_summaries();
}

}  // namespace satyrr::hmi
