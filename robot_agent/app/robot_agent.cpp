#include "robot_agent.hpp"

#include <cmath>
#include <cstdio>
#include <filesystem>

#include "satyrr/agent/link_publishing.hpp"
#include "satyrr/agent/process.hpp"
#include "satyrr/agent/status_loop.hpp"
#include "satyrr/common/clock.hpp"

namespace satyrr::robot {
namespace msg = satyrr::msg;

namespace {

CommandMode to_mode(msg::CommandMode m) {
  switch (m) {
    case msg::COMMAND_MODE_VELOCITY: return CommandMode::kVelocity;
    case msg::COMMAND_MODE_ACCELERATION: return CommandMode::kAcceleration;
    default: return CommandMode::kStop;
  }
}

}  // namespace

RobotAgent::RobotAgent(RobotAgentConfig cfg, agent::AgentOptions options)
    : cfg_(std::move(cfg)),
      options_(std::move(options)),
      session_id_(agent::new_session_id()),
      period_ns_(static_cast<std::int64_t>(std::llround(1e9 / cfg_.base.loop.rate_hz))),
      start_mono_ns_(mono_now_ns()),
      start_realtime_ns_(realtime_now_ns()),
      link_(cfg_.base.link, link::LinkSide::kRobot, session_id_) {
  // E-stop latch: restored before anything can move.
  std::string latch_file = cfg_.safety.latch_file;
  if (!options_.state_dir.empty()) {
    latch_file = (std::filesystem::path(options_.state_dir) / std::filesystem::path(latch_file).filename()).string();
  }
  latch_store_ = std::make_unique<safety::FileEstopLatchStore>(latch_file);
  const safety::LatchLoadResult latch = latch_store_->load();
  if (latch.status == safety::LatchLoadStatus::kCorrupt) {
    std::fprintf(stderr, "robot_agent: e-stop latch %s unreadable (%s): starting e-stopped\n", latch_file.c_str(),
                 latch.detail.c_str());
  } else if (latch.latch.latched()) {
    std::fprintf(stderr, "robot_agent: e-stop latch %s restored: starting e-stopped\n", latch_file.c_str());
  }
  latch_saver_ = std::make_unique<safety::EstopLatchSaver>(*latch_store_);
  core_ = std::make_unique<RobotCore>(cfg_.control, cfg_.safety, latch.latch,
                                      latch.status == safety::LatchLoadStatus::kCorrupt);
  devices_ = std::make_unique<RobotDevices>(cfg_, start_mono_ns_);
  devices_->motors().enable();

  dds_ = std::make_unique<dds::Participant>(cfg_.base.dds, "satyrr_robot_agent", 0);
  auto* cmd_topic = dds_->topic<msg::TeleopCommandPubSubType>("satyrr/teleop_command");
  auto* state_topic = dds_->topic<msg::RobotStatePubSubType>("satyrr/robot_state");
  auto* op_topic = dds_->topic<msg::OperatorControlPubSubType>("satyrr/operator_control");
  auto* link_topic = dds_->topic<msg::LinkStatsPubSubType>("satyrr/link_stats");
  state_writer_ = dds_->writer(state_topic, "state_writer");
  link_writer_ = dds_->writer(link_topic, "link_stats_writer");
  command_listener_ = std::make_unique<dds::SampleListener<msg::TeleopCommand>>(
      [this](const dds::Received<msg::TeleopCommand>& r) { on_command(r.sample, r.rx_realtime_ns); });
  operator_listener_ = std::make_unique<dds::SampleListener<msg::OperatorControl>>(
      [this](const dds::Received<msg::OperatorControl>& r) { on_operator(r.sample); });
  link_listener_ = std::make_unique<dds::SampleListener<msg::LinkStats>>(
      [this](const dds::Received<msg::LinkStats>& r) { on_peer_link_stats(r.sample); });
  dds_->reader(cmd_topic, "command_reader", command_listener_.get());
  dds_->reader(op_topic, "operator_control_reader", operator_listener_.get());
  dds_->reader(link_topic, "link_stats_reader", link_listener_.get());
}

RobotAgent::~RobotAgent() {
  if (loop_) loop_->stop();
  dds_.reset();  // listeners must outlive their readers
  if (devices_) devices_->motors().disable();
}

// DDS listener thread: count at arrival, hand the newest sample to the loop.
void RobotAgent::on_command(const msg::TeleopCommand& m, std::int64_t rx_realtime_ns) {
  const auto& h = m.header();
  const std::int64_t rx_mono = mono_now_ns();
  const link::ArrivalVerdict v = link_.rx().on_arrival({h.session_id(), h.seq(), h.sample_stamp_realtime_ns(),
                                                        h.send_stamp_realtime_ns(), rx_realtime_ns, rx_mono});
  if (v == link::ArrivalVerdict::kUseNewSession) {
    rx_session_.store(h.session_id(), std::memory_order_relaxed);
    rx_unique_.store(0, std::memory_order_relaxed);
    rx_first_seq_.store(h.seq(), std::memory_order_relaxed);
  }
  if (v == link::ArrivalVerdict::kLate) rx_unique_.fetch_add(1, std::memory_order_relaxed);
  // Another session's commands are counted by the monitor (foreign_session) and never
  // reach the loop, so they cannot crowd out the controlling session's stream; once the
  // controlling session has been silent for link.session_silence_s the monitor adopts the
  // new one, and the supervisor passes control only after its own session timeout.
  if (!link::should_use(v)) return;
  rx_highest_seq_.store(h.seq(), std::memory_order_relaxed);
  rx_unique_.fetch_add(1, std::memory_order_relaxed);
  CommandSample s;
  s.session_id = h.session_id();
  s.seq = h.seq();
  s.sample_stamp_realtime_ns = h.sample_stamp_realtime_ns();
  s.send_stamp_realtime_ns = h.send_stamp_realtime_ns();
  s.receive_stamp_realtime_ns = rx_realtime_ns;
  s.receive_mono_ns = rx_mono;
  s.mode = to_mode(m.mode());
  s.forward_velocity_mps = m.forward_velocity_mps();
  s.yaw_rate_radps = m.yaw_rate_radps();
  s.tilt_des_rad = m.tilt_des_rad();
  s.tilt_des_rate_radps = m.tilt_des_rate_radps();
  s.tilt_des_accel_radps2 = m.tilt_des_accel_radps2();
  s.arm_request = m.arm_request();
  command_slot_.write(s);
}

void RobotAgent::on_operator(const msg::OperatorControl& m) {
  OperatorSample s;
  s.session_id = m.header().session_id();
  s.estop = m.estop();
  s.estop_reset_count = m.estop_reset_count();
  s.session_ended = m.session_ended();
  operator_slot_.write(s);
}

// Listener thread of LinkStats: the HMI's offset estimate (robot - hmi) gives our one-way
// latency when the clocks are not declared synchronised.
void RobotAgent::on_peer_link_stats(const msg::LinkStats& m) {
  if (m.side() != msg::LINK_SIDE_HMI) return;
  link_.adopt_peer_clock_offset(m.clock_offset_valid(), m.clock_offset_ms());
}

// Loop thread: read devices -> RobotCore (safety, estimate, balance) -> write. The motors'
// cycle sends the previous step's command and returns their replies. Publishing after the
// step is a best-effort, keep-last-1 write that does not block.
void RobotAgent::step(std::uint64_t /*cycle*/, std::int64_t deadline_mono_ns) {
  const std::int64_t now = mono_now_ns();
  const std::int64_t device_now = devices_->device_now_mono_ns(now);
  devices_->motors().cycle(motor_command_, device_now, in_.motors);
  devices_->imu().poll(device_now, in_.imu);

  const std::uint64_t writes = command_slot_.read(in_.command);
  in_.command_present = writes > 0;
  if (in_.command_present) {
    link_.rx().on_use(writes, in_.command.receive_mono_ns, now);
    if (in_.command.seq != last_command_.seq || in_.command.session_id != last_command_.session_id) {
      commands_used_.fetch_add(1, std::memory_order_relaxed);
    }
    last_command_ = in_.command;
  }
  const link::LinkSnapshot& ls = link_snapshot_ = link_.snapshot();
  in_.link.loss_valid = ls.rx.received + ls.rx.lost >= 50;
  in_.link.loss_percent_window = ls.rx.loss_percent_window;
  in_.link.latency_valid = ls.rx.one_way.valid;
  in_.link.latency_p99_ms = ls.rx.one_way.p99_ms;

  OperatorSample op;
  if (operator_slot_.read(op) > 0) {
    in_.estop.hmi_estop = op.estop;
    in_.estop.hmi_reset = op.estop_reset_count != last_reset_count_;
    last_reset_count_ = op.estop_reset_count;
    in_.estop.ended_session_id = op.session_ended ? op.session_id : 0;
  } else {
    in_.estop.hmi_reset = false;
  }
  in_.estop.local_estop = local_estop_.load(std::memory_order_relaxed);
  in_.estop.local_reset = local_reset_.exchange(false, std::memory_order_relaxed);
  in_.now_mono_ns = now;
  in_.device_now_mono_ns = device_now;
  in_.dt_s = static_cast<double>(period_ns_) * 1e-9;

  core_->step(in_, out_);
  motor_command_ = out_.motors;
  devices_->tick(period_ns_, deadline_mono_ns);

  fill_state(out_);
  state_writer_->write(&state_msg_);
}

void RobotAgent::fill_state(const RobotStepOutput& out) {
  const auto& est = out.control.estimate;
  const auto& so = out.safety;
  const auto state = static_cast<std::uint32_t>(so.state);
  telemetry_.loop_time_ns = mono_now_ns() - start_mono_ns_;
  if (state != last_state_) {
    transitions_.push({telemetry_.loop_time_ns, state, static_cast<std::uint32_t>(so.reason), est.xd_mps});
    last_state_ = state;
  }
  telemetry_.safety_state = state;
  telemetry_.safety_reason = static_cast<std::uint32_t>(so.reason);
  telemetry_.command_status = static_cast<std::uint32_t>(so.command_status);
  telemetry_.motors_damped = so.motor_mode == safety::MotorMode::kDamped;
  telemetry_.estimate_valid = est.valid;
  telemetry_.pitch_rad = est.pitch_rad;
  telemetry_.velocity_mps = est.xd_mps;
  telemetry_.velocity_des_mps = out.control.reference.xd_mps;
  telemetry_.position_m = est.x_m;
  telemetry_.yaw_rad = est.yaw_rad;
  if (est.valid) telemetry_.max_abs_pitch_rad = std::max(telemetry_.max_abs_pitch_rad, std::abs(est.pitch_rad));
  if (const auto* sim = devices_->simulation()) {
    telemetry_.max_abs_true_pitch_rad = std::max(telemetry_.max_abs_true_pitch_rad, std::abs(sim->truth().pitch_rad));
  }
  telemetry_.fell = telemetry_.fell || out.control.fallen;
  telemetry_.device_faults = so.fault_flags;
  for (std::size_t i = 0; i < kMotorCount; ++i) telemetry_.device_faults |= in_.motors.motor_faults[i] << (4 * i);
  telemetry_.device_faults |= in_.motors.bus_faults << 16;
  telemetry_.controller_session_id = so.controller_session_id;
  telemetry_.rejected_foreign_commands = so.counters.rejected_foreign_commands + link_snapshot_.rx.foreign_session;
  telemetry_.latch = so.latch;
  telemetry_.latch_version = so.latch_version;
  telemetry_slot_.write(telemetry_);

  auto& echo = state_msg_.echo();
  echo.valid(in_.command_present && last_command_.session_id == rx_session_.load(std::memory_order_relaxed));
  echo.session_id(last_command_.session_id);
  echo.seq(last_command_.seq);
  echo.send_stamp_realtime_ns(last_command_.send_stamp_realtime_ns);
  echo.receive_stamp_realtime_ns(last_command_.receive_stamp_realtime_ns);
  state_msg_.cmd_received_count(rx_unique_.load(std::memory_order_relaxed));
  state_msg_.cmd_first_seq(rx_first_seq_.load(std::memory_order_relaxed));
  state_msg_.cmd_highest_seq(rx_highest_seq_.load(std::memory_order_relaxed));
  state_msg_.safety_state(static_cast<msg::SafetyState>(state));
  state_msg_.safety_reason(static_cast<std::uint32_t>(so.reason));
  state_msg_.motors_damped(telemetry_.motors_damped);
  state_msg_.controller_session_id(so.controller_session_id);
  state_msg_.rejected_foreign_commands(static_cast<std::uint32_t>(telemetry_.rejected_foreign_commands));
  state_msg_.balance_valid(est.valid);
  state_msg_.pitch_rad(est.pitch_rad);
  state_msg_.pitch_rate_radps(est.pitch_rate_radps);
  state_msg_.position_m(est.x_m);
  state_msg_.velocity_mps(est.xd_mps);
  state_msg_.yaw_rad(est.yaw_rad);
  state_msg_.yaw_rate_radps(est.yaw_rate_radps);
  state_msg_.height_m(est.height_m);
  state_msg_.velocity_des_mps(out.control.reference.xd_mps);
  state_msg_.wheel_torque_nm({out.control.wheel_torque_nm[0], out.control.wheel_torque_nm[1]});
  state_msg_.hip_torque_nm({out.control.hip_torque_nm[0], out.control.hip_torque_nm[1]});
  state_msg_.device_fault_flags(telemetry_.device_faults);
  state_msg_.loop_overruns(static_cast<std::uint32_t>(loop_->overruns()));
  agent::stamp_header(state_msg_.header(), session_id_, state_seq_);
}

// Status thread.
void RobotAgent::publish_link_stats() {
  agent::publish_link_stats(link_, command_listener_->deadline_missed(), command_listener_->liveliness_lost(), session_id_,
                            link_seq_, link_msg_, *link_writer_);
}

// Status thread: the local e-stop input (file I/O never happens in the loop).
void RobotAgent::poll_local_estop() {
  const std::string& f = cfg_.devices.local_estop_file;
  if (f.empty()) return;
  std::error_code ec;
  local_estop_.store(std::filesystem::exists(f, ec), std::memory_order_relaxed);
  const std::string reset = f + ".reset";
  if (std::filesystem::exists(reset, ec)) {
    std::filesystem::remove(reset, ec);
    local_reset_.store(true, std::memory_order_relaxed);
  }
}

int RobotAgent::run() {
  loop_ = std::make_unique<agent::LoopThread>(period_ns_, cfg_.base.realtime,
                                              [this](std::uint64_t c, std::int64_t d) { step(c, d); });
  loop_->start();
  for (const auto& w : loop_->realtime_warnings()) std::fprintf(stderr, "robot_agent: warning: %s\n", w.c_str());
  std::fprintf(stderr, "robot_agent: %s, %.0f Hz, session %016llx\n", devices_->description(),
               cfg_.base.loop.rate_hz, static_cast<unsigned long long>(session_id_));

  RobotTelemetry t{};
  std::string latch_error;
  auto drain_and_save = [&] {
    telemetry_slot_.read(t);
    SafetyTransition tr;
    while (transitions_.pop(tr)) transition_log_.push_back(tr);
    return latch_saver_->poll(t.latch, t.latch_version, &latch_error);
  };
  agent::run_status_loop(cfg_.base.loop, options_, *loop_, start_mono_ns_, [&] {
    poll_local_estop();
    publish_link_stats();
    if (!drain_and_save()) std::fprintf(stderr, "robot_agent: cannot save the e-stop latch: %s\n", latch_error.c_str());
    return status_line(t);
  });
  loop_->stop();
  drain_and_save();
  devices_->motors().disable();
  dds_.reset();  // no listener callbacks after this: the monitor's final summaries are exact
  link_.refresh_summaries();
  print_summary(t);
  const auto state = static_cast<safety::SafetyState>(t.safety_state);
  return state == safety::SafetyState::kFaulted || state == safety::SafetyState::kFallen ? agent::kExitSafetyStop
                                                                                         : agent::kExitOk;
}

}  // namespace satyrr::robot
