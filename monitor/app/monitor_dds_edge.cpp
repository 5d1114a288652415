#include "monitor_dds_edge.hpp"

#include "satyrr/msg_names/msg_names.hpp"
#include "satyrr/topics/topic_table.hpp"

namespace satyrr::monitor {
namespace msg = satyrr::wire;

namespace {

const char* mode_name(std::uint32_t m) {
  switch (m) {
    case msg::COMMAND_MODE_STOP:
      return "stop";
    case msg::COMMAND_MODE_VELOCITY:
      return "velocity";
    case msg::COMMAND_MODE_ACCELERATION:
      return "acceleration";
  }
  return "unknown";
}

const char* source_name(std::uint32_t s) {
  switch (s) {
    case msg::INPUT_SOURCE_SCRIPTED:
      return "scripted";
    case msg::INPUT_SOURCE_TORSO:
      return "torso";
    case msg::INPUT_SOURCE_FORCE_PLATE:
      return "force_plate";
    case msg::INPUT_SOURCE_JOYSTICK:
      return "joystick";
  }
  return "unknown";
}

const char* stop_name(std::uint32_t r) {
  switch (r) {
    case msg::HMI_STOP_NONE:
      return "none";
    case msg::HMI_STOP_NOBODY_ON_PLATE:
      return "nobody_on_plate";
    case msg::HMI_STOP_DEVICE_FAULT:
      return "device_fault";
    case msg::HMI_STOP_KINEMATICS_FAULT:
      return "kinematics_fault";
    case msg::HMI_STOP_JOYSTICK_DISCONNECTED:
      return "joystick_disconnected";
    case msg::HMI_STOP_LINK_DOWN:
      return "link_down";
  }
  return "unknown";
}

const char* method_name(std::uint32_t m) {
  switch (m) {
    case msg::ONE_WAY_METHOD_NONE:
      return "none";
    case msg::ONE_WAY_METHOD_SYNCHRONISED_CLOCKS:
      return "sync";
    case msg::ONE_WAY_METHOD_OFFSET_ESTIMATE:
      return "offset";
  }
  return "unknown";
}

LatencyView to_view(const msg::LatencySummary& l) {
  LatencyView v;
  v.valid = l.valid();
  v.p50_ms = l.p50_ms();
  v.p99_ms = l.p99_ms();
  v.max_ms = l.max_ms();
  return v;
}

StreamAge age(std::uint64_t samples, std::int64_t last_mono_ns, std::int64_t now_mono_ns) {
  StreamAge a;
  a.received = samples > 0;
  a.samples = samples;
  a.age_s = a.received ? static_cast<double>(now_mono_ns - last_mono_ns) * 1e-9 : 0.0;
  return a;
}

}  // namespace

MonitorDdsEdge::MonitorDdsEdge(const dds::DdsConfig& dds) {
  dds_ = std::make_unique<dds::Participant>(dds, "satyrr_monitor", kMonitorParticipantId);
  auto& p = *dds_;
  state_reader_ = std::make_unique<dds::ReaderEndpoint<msg::RobotStatePubSubType>>(
      p, topics::kRobotState, [this](const auto& r) { on_robot_state(r); });
  command_reader_ = std::make_unique<dds::ReaderEndpoint<msg::TeleopCommandPubSubType>>(
      p, topics::kTeleopCommand, [this](const auto& r) { on_command(r); });
  hmi_reader_ = std::make_unique<dds::ReaderEndpoint<msg::HmiStatePubSubType>>(
      p, topics::kHmiState, [this](const auto& r) { on_hmi_state(r); });
  link_reader_ = std::make_unique<dds::ReaderEndpoint<msg::LinkStatsPubSubType>>(
      p, topics::kLinkStats, [this](const auto& r) { on_link_stats(r); });
}

MonitorDdsEdge::~MonitorDdsEdge() { dds_.reset(); }  // the readers' listeners outlive the readers

void MonitorDdsEdge::on_robot_state(const dds::Received<msg::RobotState>& r) {
  const auto& m = r.sample;
  RobotView v;
  v.session_id = m.header().session_id();
  v.seq = m.header().seq();
  v.safety_state = msg_names::safety_state_name(static_cast<std::uint32_t>(m.safety_state()));
  v.safety_reason = msg_names::safety_reason_name(m.safety_reason());
  v.motors_damped = m.motors_damped();
  v.controller_session_id = m.controller_session_id();
  v.balance_valid = m.balance_valid();
  v.pitch_rad = m.pitch_rad();
  v.pitch_rate_radps = m.pitch_rate_radps();
  v.position_m = m.position_m();
  v.velocity_mps = m.velocity_mps();
  v.velocity_des_mps = m.velocity_des_mps();
  v.yaw_rad = m.yaw_rad();
  v.yaw_rate_radps = m.yaw_rate_radps();
  v.height_m = m.height_m();
  for (std::size_t i = 0; i < 2; ++i) {
    v.wheel_torque_nm[i] = m.wheel_torque_nm()[i];
    v.hip_torque_nm[i] = m.hip_torque_nm()[i];
  }
  v.device_fault_flags = m.device_fault_flags();
  for (unsigned bit = 0; bit < 32; ++bit) {
    if ((v.device_fault_flags >> bit) & 1U)
      v.device_faults.push_back(msg_names::device_fault_bit_name(bit));
  }
  v.loop_overruns = m.loop_overruns();
  v.cmd_received_count = m.cmd_received_count();
  std::lock_guard<std::mutex> lock(mu_);
  views_.robot = std::move(v);
  ++robot_rx_.samples;
  robot_rx_.last_mono_ns = r.rx_mono_ns;
}

void MonitorDdsEdge::on_command(const dds::Received<msg::TeleopCommand>& r) {
  const auto& m = r.sample;
  CommandView v;
  v.session_id = m.header().session_id();
  v.seq = m.header().seq();
  v.mode = mode_name(m.mode());
  v.source = source_name(m.source());
  v.forward_velocity_mps = m.forward_velocity_mps();
  v.yaw_rate_radps = m.yaw_rate_radps();
  v.tilt_des_rad = m.tilt_des_rad();
  v.arm_request = m.arm_request();
  std::lock_guard<std::mutex> lock(mu_);
  views_.command = std::move(v);
  ++command_rx_.samples;
  command_rx_.last_mono_ns = r.rx_mono_ns;
}

void MonitorDdsEdge::on_hmi_state(const dds::Received<msg::HmiState>& r) {
  const auto& m = r.sample;
  HmiView v;
  v.p_x_input_m = m.p_x_input_m();
  v.torso_px_m = m.torso_px_m();
  v.torso_gamma_rad = m.torso_gamma_rad();
  v.theta_h_rad = m.theta_h_rad();
  v.actuator_force_n[0] = m.actuator_force_n()[0];
  v.actuator_force_n[1] = m.actuator_force_n()[1];
  v.nobody_on_plate = m.nobody_on_plate();
  v.stop_reason = stop_name(m.stop_reason());
  v.link_up = m.link_up();
  v.estop = m.estop();
  std::lock_guard<std::mutex> lock(mu_);
  views_.hmi = std::move(v);
  ++hmi_rx_.samples;
  hmi_rx_.last_mono_ns = r.rx_mono_ns;
}

void MonitorDdsEdge::on_link_stats(const dds::Received<msg::LinkStats>& r) {
  const auto& m = r.sample;
  LinkView v;
  const auto& rx = m.rx();
  v.received = rx.received();
  v.lost = rx.lost();
  v.loss_percent_window = rx.loss_percent_window();
  v.loss_percent_total = rx.loss_percent_total();
  v.max_loss_run = rx.max_loss_run();
  v.one_way = to_view(rx.one_way());
  v.age_at_use = to_view(rx.age_at_use());
  v.rtt = to_view(m.rtt());
  v.one_way_method = method_name(m.one_way_method());
  v.deadline_missed = m.deadline_missed();
  v.liveliness_lost = m.liveliness_lost();
  // The robot measures the command link (HMI -> robot), the HMI the state link (robot -> HMI).
  const bool robot_side = m.side() == msg::LINK_SIDE_ROBOT;
  std::lock_guard<std::mutex> lock(mu_);
  (robot_side ? views_.link_command : views_.link_state) = std::move(v);
  Arrival& a = robot_side ? link_command_rx_ : link_state_rx_;
  ++a.samples;
  a.last_mono_ns = r.rx_mono_ns;
}

MonitorSnapshot MonitorDdsEdge::snapshot(std::int64_t now_mono_ns,
                                         std::int64_t start_mono_ns) const {
  MonitorSnapshot s;
  {
    std::lock_guard<std::mutex> lock(mu_);
    s = views_;
    s.robot.stream = age(robot_rx_.samples, robot_rx_.last_mono_ns, now_mono_ns);
    s.command.stream = age(command_rx_.samples, command_rx_.last_mono_ns, now_mono_ns);
    s.hmi.stream = age(hmi_rx_.samples, hmi_rx_.last_mono_ns, now_mono_ns);
    s.link_command.stream =
        age(link_command_rx_.samples, link_command_rx_.last_mono_ns, now_mono_ns);
    s.link_state.stream = age(link_state_rx_.samples, link_state_rx_.last_mono_ns, now_mono_ns);
  }
  s.t_s = static_cast<double>(now_mono_ns - start_mono_ns) * 1e-9;
  s.secure = dds_->secure();
  s.unauthenticated_participants = dds_->unauthenticated_participants();
  for (const auto& [topic, n] : dds_->deserialise_failures()) s.undecodable_samples += n;
  return s;
}

std::size_t MonitorDdsEdge::writer_count() const { return dds_->writer_count(); }
std::size_t MonitorDdsEdge::reader_count() const { return dds_->reader_count(); }

}  // namespace satyrr::monitor
