#include "hmi_agent.hpp"

#include <chrono>
#include <cmath>
#include <cstdio>
#include <thread>

#include "satyrr/agent/link_publishing.hpp"
#include "satyrr/agent/process.hpp"
#include "satyrr/agent/status_loop.hpp"
#include "satyrr/common/clock.hpp"

namespace satyrr::hmi {
namespace msg = satyrr::msg;

namespace {

msg::CommandMode to_msg(CommandMode m) {
  switch (m) {
    case CommandMode::kVelocity: return msg::COMMAND_MODE_VELOCITY;
    case CommandMode::kAcceleration: return msg::COMMAND_MODE_ACCELERATION;
    default: return msg::COMMAND_MODE_STOP;
  }
}

msg::InputSource to_msg(InputSource s) {
  switch (s) {
    case InputSource::kForcePlate: return msg::INPUT_SOURCE_FORCE_PLATE;
    case InputSource::kJoystick: return msg::INPUT_SOURCE_JOYSTICK;
    default: return msg::INPUT_SOURCE_TORSO;
  }
}

constexpr std::int64_t kAutoArmDelayNs = 300'000'000;
constexpr std::int64_t kAutoArmRepeatNs = 1'000'000'000;

bool robot_driving(std::uint32_t s) {
  return s == msg::SAFETY_STATE_TELEOPERATED || s == msg::SAFETY_STATE_DEGRADED;
}
bool robot_waits_for_arm(std::uint32_t s) {
  return s == msg::SAFETY_STATE_BALANCING || s == msg::SAFETY_STATE_SAFE_STOP;
}

}  // namespace

HmiAgent::HmiAgent(HmiAgentConfig cfg, agent::AgentOptions options)
    : cfg_(std::move(cfg)),
      options_(std::move(options)),
      session_id_(agent::new_session_id()),
      period_ns_(static_cast<std::int64_t>(std::llround(1e9 / cfg_.base.loop.rate_hz))),
      link_(cfg_.base.link, link::LinkSide::kHmi, session_id_) {
  hmi_state_every_ = static_cast<std::uint32_t>(std::max(1.0, std::round(cfg_.base.loop.rate_hz / cfg_.op.hmi_state_rate_hz)));
  if (cfg_.input == InputKind::kDevices) {
    pipeline_ = std::make_unique<HmiPipeline>(cfg_.setup.core);
    device_ = hmi_io::make_hmi_device(cfg_.setup, static_cast<double>(period_ns_) * 1e-9);
    sim_device_ = dynamic_cast<hmi_io::SimHmiDevice*>(device_.get());
    if (cfg_.setup.core.pilot.source == InputSource::kJoystick) {
      joystick_ = std::make_unique<hmi_io::JoystickDevice>(cfg_.setup.joystick_device, cfg_.setup.joystick_axes);
    }
  }
  if (!cfg_.op.fifo.empty()) fifo_ = std::make_unique<OperatorFifo>(cfg_.op.fifo);

  dds_ = std::make_unique<dds::Participant>(cfg_.base.dds, "satyrr_hmi_agent", 1);
  auto* cmd_topic = dds_->topic<msg::TeleopCommandPubSubType>("satyrr/teleop_command");
  auto* state_topic = dds_->topic<msg::RobotStatePubSubType>("satyrr/robot_state");
  auto* link_topic = dds_->topic<msg::LinkStatsPubSubType>("satyrr/link_stats");
  auto* op_topic = dds_->topic<msg::OperatorControlPubSubType>("satyrr/operator_control");
  auto* ff_topic = dds_->topic<msg::ForceFeedbackPubSubType>("satyrr/force_feedback");
  auto* hmi_topic = dds_->topic<msg::HmiStatePubSubType>("satyrr/hmi_state");
  command_writer_ = dds_->writer(cmd_topic, "command_writer");
  link_writer_ = dds_->writer(link_topic, "link_stats_writer");
  operator_writer_ = dds_->writer(op_topic, "operator_control_writer");
  hmi_state_writer_ = dds_->writer(hmi_topic, "hmi_state_writer");
  state_listener_ = std::make_unique<dds::SampleListener<msg::RobotState>>(
      [this](const dds::Received<msg::RobotState>& r) { on_robot_state(r.sample, r.rx_realtime_ns); });
  // The robot's LinkStats are for operators and logs (the HMI's own monitor is local).
  link_listener_ = std::make_unique<dds::SampleListener<msg::LinkStats>>([](const dds::Received<msg::LinkStats>&) {});
  ff_listener_ = std::make_unique<dds::SampleListener<msg::ForceFeedback>>(
      [this](const dds::Received<msg::ForceFeedback>& r) { on_force_feedback(r.sample); });
  dds_->reader(state_topic, "state_reader", state_listener_.get());
  dds_->reader(link_topic, "link_stats_reader", link_listener_.get());
  dds_->reader(ff_topic, "force_feedback_reader", ff_listener_.get());
  publish_operator_control(false);
}

HmiAgent::~HmiAgent() {
  if (loop_) loop_->stop();
  dds_.reset();
}

// DDS listener thread.
void HmiAgent::on_robot_state(const msg::RobotState& m, std::int64_t rx_realtime_ns) {
  const auto& h = m.header();
  const std::int64_t rx_mono = mono_now_ns();
  const link::ArrivalVerdict v = link_.rx().on_arrival({h.session_id(), h.seq(), h.sample_stamp_realtime_ns(),
                                                        h.send_stamp_realtime_ns(), rx_realtime_ns, rx_mono});
  if (v == link::ArrivalVerdict::kUseNewSession) robot_sessions_seen_.fetch_add(1, std::memory_order_relaxed);
  if (!link::should_use(v)) return;
  states_received_.fetch_add(1, std::memory_order_relaxed);
  robot_session_.store(h.session_id(), std::memory_order_relaxed);
  RobotStateSample s;
  s.session_id = h.session_id();
  s.seq = h.seq();
  s.receive_mono_ns = rx_mono;
  s.safety_state = static_cast<std::uint32_t>(m.safety_state());
  s.safety_reason = m.safety_reason();
  s.balance_valid = m.balance_valid();
  s.pitch_rad = m.pitch_rad();
  s.velocity_mps = m.velocity_mps();
  s.position_m = m.position_m();
  s.controller_session_id = m.controller_session_id();
  s.motors_damped = m.motors_damped();
  state_slot_.write(s);

  const auto& e = m.echo();
  if (!e.valid() || e.session_id() != session_id_) return;
  robot_rx_count_.store(m.cmd_received_count(), std::memory_order_relaxed);
  robot_rx_first_.store(m.cmd_first_seq(), std::memory_order_relaxed);
  robot_rx_highest_.store(m.cmd_highest_seq(), std::memory_order_relaxed);
  echoed_seq_.store(e.seq(), std::memory_order_relaxed);
  // t1 our send, t2 robot receive, t3 robot send, t4 our receive.
  link_.on_echo(e.session_id(), e.seq(),
                {e.send_stamp_realtime_ns(), e.receive_stamp_realtime_ns(), h.send_stamp_realtime_ns(), rx_realtime_ns},
                rx_mono);
}

void HmiAgent::on_force_feedback(const msg::ForceFeedback& m) {
  ForceFeedbackInput f;
  f.present = true;
  f.valid = m.valid();
  f.receive_stamp_mono_ns = mono_now_ns();
  for (int i = 0; i < 3; ++i) {
    f.force_n[i] = m.force_n()[static_cast<std::size_t>(i)];
    f.torque_nm[i] = m.torque_nm()[static_cast<std::size_t>(i)];
  }
  ff_slot_.write(f);
}

// Loop thread: read -> pipeline -> write actuators -> publish the command.
void HmiAgent::step(std::uint64_t /*cycle*/, std::int64_t deadline_mono_ns) {
  if (loop_start_mono_ns_ == 0) loop_start_mono_ns_ = deadline_mono_ns;
  const std::int64_t now = mono_now_ns();
  const double t_s = static_cast<double>(deadline_mono_ns - loop_start_mono_ns_) * 1e-9;
  const std::uint64_t writes = state_slot_.read(robot_);
  if (writes > 0) link_.rx().on_use(writes, robot_.receive_mono_ns, now);
  const bool link_up =
      writes > 0 && static_cast<double>(now - robot_.receive_mono_ns) * 1e-9 < cfg_.op.link_timeout_s;
  link_up_.store(link_up, std::memory_order_relaxed);

  compute_command(now, t_s, link_up);

  // Arming: the operator's explicit "arm" (FIFO), or the simulated operator's automatic arm
  // while the robot waits for it: a short press a moment after the robot is ready (the robot
  // must first have seen arm_request low in this session's stream: arming acts on a rising
  // edge), repeated every second until the robot is driven — as a person would press again.
  if (robot_.safety_state != last_robot_state_) {
    next_auto_arm_mono_ns_ = now + kAutoArmDelayNs;
    last_robot_state_ = robot_.safety_state;
  }
  if (cfg_.op.auto_arm && link_up && robot_waits_for_arm(robot_.safety_state) && now >= next_auto_arm_mono_ns_) {
    arm_from_mono_ns_.store(now, std::memory_order_relaxed);
    arm_until_mono_ns_.store(now + static_cast<std::int64_t>(cfg_.op.arm_pulse_s * 1e9), std::memory_order_relaxed);
    next_auto_arm_mono_ns_ = now + kAutoArmRepeatNs;
  }
  const bool arm = now >= arm_from_mono_ns_.load(std::memory_order_relaxed) &&
                   now < arm_until_mono_ns_.load(std::memory_order_relaxed);
  command_msg_.arm_request(arm);

  auto& h = command_msg_.header();
  h.session_id(session_id_);
  h.seq(command_seq_.load(std::memory_order_relaxed) + 1);
  const std::int64_t now_rt = realtime_now_ns();
  h.send_stamp_realtime_ns(now_rt);
  command_writer_->write(&command_msg_);
  command_seq_.store(h.seq(), std::memory_order_relaxed);
  if (++steps_ % hmi_state_every_ == 0) publish_hmi_state(link_up);
}

void HmiAgent::compute_command(std::int64_t now, double t_s, bool link_up) {
  std::uint32_t stop = msg::HMI_STOP_NONE;
  if (cfg_.input == InputKind::kScripted) {
    // The scripted operator behaves like a person: it stands still (zero command) while the
    // robot waits to be armed, and plays its profile from the moment the robot is driven.
    const bool driving = link_up && robot_driving(robot_.safety_state);
    if (driving && script_start_s_ < 0.0) script_start_s_ = t_s;
    const ScriptOutput o = driving && script_start_s_ >= 0.0 ? evaluate(cfg_.script, t_s - script_start_s_) : ScriptOutput{};
    command_msg_.mode(msg::COMMAND_MODE_VELOCITY);
    command_msg_.source(msg::INPUT_SOURCE_SCRIPTED);
    command_msg_.forward_velocity_mps(o.forward_velocity_mps);
    command_msg_.yaw_rate_radps(o.yaw_rate_radps);
    command_msg_.tilt_des_rad(0.0);
    command_msg_.tilt_des_rate_radps(0.0);
    command_msg_.tilt_des_accel_radps2(0.0);
    command_msg_.header().sample_stamp_realtime_ns(realtime_now_ns());
  } else {
    if (sim_device_ != nullptr && cfg_.goal.enabled) {
      OperatorView view{robot_.balance_valid, link_up && robot_driving(robot_.safety_state), robot_.position_m,
                        robot_.velocity_mps};
      sim_device_->pilot().set_target_override({operator_lean_target_m(cfg_.goal, cfg_.setup.core.pilot, view), 0.0, true});
    }
    device_->read(in_.raw, now);
    if (joystick_) in_.joystick = joystick_->poll();
    // Force feedback only while the robot link is up: on a link loss it ramps out, the
    // local spring stays (the operator is leaning on it).
    ForceFeedbackInput ff{};
    if (link_up) ff_slot_.read(ff);
    in_.force_feedback = ff;
    in_.actuators_enable = true;
    in_.now_mono_ns = now;
    pipeline_->step(in_, static_cast<double>(period_ns_) * 1e-9, out_);
    device_->write(out_.actuator_force_n, true, now);
    command_msg_.mode(to_msg(out_.mode));
    command_msg_.source(to_msg(out_.source));
    command_msg_.forward_velocity_mps(out_.forward_velocity_mps);
    command_msg_.yaw_rate_radps(out_.yaw_rate_radps);
    command_msg_.tilt_des_rad(out_.tilt_des_rad);
    command_msg_.tilt_des_rate_radps(out_.tilt_des_rate_radps);
    command_msg_.tilt_des_accel_radps2(out_.tilt_des_accel_radps2);
    command_msg_.header().sample_stamp_realtime_ns(out_.sample_stamp_realtime_ns);
    stop = static_cast<std::uint32_t>(out_.stop_reason);
  }
  if (!link_up) {
    // Link down: stop commanding motion (the robot safe-stops on its own as well).
    command_msg_.mode(msg::COMMAND_MODE_STOP);
    command_msg_.forward_velocity_mps(0.0);
    command_msg_.yaw_rate_radps(0.0);
    command_msg_.tilt_des_rad(0.0);
    command_msg_.tilt_des_rate_radps(0.0);
    command_msg_.tilt_des_accel_radps2(0.0);
    if (stop == msg::HMI_STOP_NONE) stop = msg::HMI_STOP_LINK_DOWN;
  }
  stop_reason_.store(stop, std::memory_order_relaxed);
  last_velocity_cmd_.store(command_msg_.forward_velocity_mps(), std::memory_order_relaxed);
  robot_position_.store(robot_.position_m, std::memory_order_relaxed);
  robot_state_seen_.store(robot_.safety_state, std::memory_order_relaxed);
  robot_reason_seen_.store(robot_.safety_reason, std::memory_order_relaxed);
}

void HmiAgent::publish_hmi_state(bool link_up) {
  auto& m = hmi_state_msg_;
  const auto& o = out_;
  m.force_n({o.wrench.force_n.x(), o.wrench.force_n.y(), o.wrench.force_n.z()});
  m.moment_nm({o.wrench.moment_nm.x(), o.wrench.moment_nm.y(), o.wrench.moment_nm.z()});
  m.cop_valid(o.cop_valid);
  m.cop_x_m(o.cop_x_m);
  m.cop_y_m(o.cop_y_m);
  m.nobody_on_plate(o.nobody_on_plate);
  m.torso_px_m(o.torso_px_m);
  m.torso_gamma_rad(o.torso_gamma_rad);
  m.p_x_input_m(o.p_x_input_m);
  m.theta_h_rad(o.theta_h_rad);
  m.sensitivity_mps_per_rad(o.sensitivity_mps_per_rad);
  m.actuator_force_n({o.actuator_force_n[0], o.actuator_force_n[1]});
  m.spring_ramp(o.spring_ramp);
  m.feedback_ramp(o.feedback_ramp);
  m.stop_reason(static_cast<msg::HmiStopReason>(stop_reason_.load(std::memory_order_relaxed)));
  m.link_up(link_up);
  m.estop(estop_.load(std::memory_order_relaxed));
  auto& h = m.header();
  h.session_id(session_id_);
  h.seq(++hmi_state_seq_);
  const std::int64_t now_rt = realtime_now_ns();
  h.sample_stamp_realtime_ns(o.sample_stamp_realtime_ns != 0 ? o.sample_stamp_realtime_ns : now_rt);
  h.send_stamp_realtime_ns(now_rt);
  hmi_state_writer_->write(&m);
}

// Status thread.
void HmiAgent::publish_operator_control(bool session_ended) {
  operator_msg_.estop(estop_.load(std::memory_order_relaxed));
  operator_msg_.estop_reset_count(estop_reset_count_);
  operator_msg_.session_ended(session_ended);
  agent::stamp_header(operator_msg_.header(), session_id_, operator_seq_);
  operator_writer_->write(&operator_msg_);
}

void HmiAgent::handle_operator_words() {
  if (!fifo_) return;
  for (const auto& w : fifo_->poll()) {
    if (w == "arm") {
      const std::int64_t now = mono_now_ns();
      arm_from_mono_ns_.store(now);
      arm_until_mono_ns_.store(now + static_cast<std::int64_t>(cfg_.op.arm_pulse_s * 1e9));
      arms_sent_.fetch_add(1);
    } else if (w == "estop") {
      estop_.store(true);
      publish_operator_control(false);
    } else if (w == "reset") {
      estop_.store(false);
      ++estop_reset_count_;
      publish_operator_control(false);
    } else {
      std::fprintf(stderr, "hmi_agent: operator FIFO: unknown command '%s' (arm, estop, reset)\n", w.c_str());
    }
  }
}

void HmiAgent::publish_link_stats() {
  agent::publish_link_stats(link_, state_listener_->deadline_missed(), state_listener_->liveliness_lost(), session_id_,
                            link_seq_, link_msg_, *link_writer_);
}

int HmiAgent::run() {
  loop_ = std::make_unique<agent::LoopThread>(period_ns_, cfg_.base.realtime,
                                              [this](std::uint64_t c, std::int64_t d) { step(c, d); });
  loop_->start();
  for (const auto& w : loop_->realtime_warnings()) std::fprintf(stderr, "hmi_agent: warning: %s\n", w.c_str());

  int ticks = 0;
  agent::run_status_loop(cfg_.base.loop, options_, *loop_, mono_now_ns(), [&] {
    handle_operator_words();
    if (++ticks % std::max(1, static_cast<int>(cfg_.base.loop.status_rate_hz / 2.0)) == 0) {
      publish_operator_control(false);  // ~2 Hz heartbeat of the reliable, durable topic
    }
    publish_link_stats();
    return status_line();
  });
  // Announce the end of this session so control can pass to another HMI at once.
  publish_operator_control(true);
  operator_writer_->wait_for_acknowledgments(eprosima::fastrtps::Duration_t(0, 200'000'000));
  loop_->stop();
  dds_.reset();  // no listener callbacks after this: the monitor's final summaries are exact
  link_.refresh_summaries();
  print_summary();
  return agent::kExitOk;
}

}  // namespace satyrr::hmi
