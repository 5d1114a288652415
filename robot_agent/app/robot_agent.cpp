#include "robot_agent.hpp"

#include <cstdio>
#include <fstream>
#include <sstream>

#include <yaml-cpp/yaml.h>

#include "satyrr/agent/link_publishing.hpp"
#include "satyrr/agent/process.hpp"
#include "satyrr/agent/status_printer.hpp"
#include "satyrr/common/clock.hpp"
#include "satyrr/link/link_format.hpp"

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
      link_(cfg_.base.link, link::LinkSide::kRobot, session_id_) {
  dds_ = std::make_unique<dds::Participant>(cfg_.base.dds, "satyrr_robot_agent", 0);
  auto* cmd_topic = dds_->topic("satyrr/teleop_command",
                                eprosima::fastdds::dds::TypeSupport(new msg::TeleopCommandPubSubType()));
  auto* state_topic = dds_->topic("satyrr/robot_state",
                                  eprosima::fastdds::dds::TypeSupport(new msg::RobotStatePubSubType()));
  state_writer_ = dds_->writer(state_topic, "state_writer");
  command_listener_ = std::make_unique<dds::SampleListener<msg::TeleopCommand>>(
      [this](const msg::TeleopCommand& m, std::int64_t rx) { on_command(m, rx); });
  dds_->reader(cmd_topic, "command_reader", command_listener_.get());
  auto* link_topic = dds_->topic("satyrr/link_stats",
                                 eprosima::fastdds::dds::TypeSupport(new msg::LinkStatsPubSubType()));
  link_writer_ = dds_->writer(link_topic, "link_stats_writer");
  link_listener_ = std::make_unique<dds::SampleListener<msg::LinkStats>>(
      [this](const msg::LinkStats& m, std::int64_t) { on_peer_link_stats(m); });
  dds_->reader(link_topic, "link_stats_reader", link_listener_.get());
}

RobotAgent::~RobotAgent() {
  if (loop_) loop_->stop();
  dds_.reset();  // listeners must outlive their readers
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

// Loop thread: read -> (estimate -> control) -> write. Publishing after the step is a
// best-effort, keep-last-1 write that does not block.
void RobotAgent::step(std::uint64_t /*cycle*/, std::int64_t /*deadline_mono_ns*/) {
  CommandSample cmd;
  const std::uint64_t writes = command_slot_.read(cmd);
  const bool have_command = writes > 0;
  if (have_command) link_.rx().on_use(writes, cmd.receive_mono_ns, mono_now_ns());
  if (have_command && (cmd.seq != last_command_.seq || cmd.session_id != last_command_.session_id)) {
    last_command_ = cmd;
    commands_used_.fetch_add(1, std::memory_order_relaxed);
  }

  auto& echo = state_msg_.echo();
  echo.valid(have_command);
  echo.session_id(last_command_.session_id);
  echo.seq(last_command_.seq);
  echo.send_stamp_realtime_ns(last_command_.send_stamp_realtime_ns);
  echo.receive_stamp_realtime_ns(last_command_.receive_stamp_realtime_ns);
  state_msg_.cmd_received_count(rx_unique_.load(std::memory_order_relaxed));
  state_msg_.cmd_first_seq(rx_first_seq_.load(std::memory_order_relaxed));
  state_msg_.cmd_highest_seq(rx_highest_seq_.load(std::memory_order_relaxed));
  state_msg_.safety_state(msg::SAFETY_STATE_IDLE);
  state_msg_.balance_valid(false);  // filled by the balance controller
  state_msg_.loop_overruns(static_cast<std::uint32_t>(loop_->overruns()));

  auto& h = state_msg_.header();
  h.session_id(session_id_);
  h.seq(++state_seq_);
  const std::int64_t now_rt = realtime_now_ns();
  h.sample_stamp_realtime_ns(now_rt);
  h.send_stamp_realtime_ns(now_rt);
  state_writer_->write(&state_msg_);
}

// Listener thread of LinkStats: the HMI's offset estimate (robot - hmi) gives our one-way
// latency when the clocks are not declared synchronised.
void RobotAgent::on_peer_link_stats(const msg::LinkStats& m) {
  if (m.side() != msg::LINK_SIDE_HMI) return;
  link_.adopt_peer_clock_offset(m.clock_offset_valid(), m.clock_offset_ms());
}

// Status thread.
void RobotAgent::publish_link_stats() {
  link_.note_deadline_missed(command_listener_->deadline_missed());
  link_.note_liveliness_lost(command_listener_->liveliness_lost());
  agent::fill_link_stats(link_.snapshot(), link_msg_);
  auto& h = link_msg_.header();
  h.session_id(session_id_);
  h.seq(++link_seq_);
  const std::int64_t now = realtime_now_ns();
  h.sample_stamp_realtime_ns(now);
  h.send_stamp_realtime_ns(now);
  link_writer_->write(&link_msg_);
}

std::string RobotAgent::status_line() const {
  std::ostringstream os;
  os << "robot  cycles " << loop_->cycles() << "  overruns " << loop_->overruns() << "  cmd rx "
     << rx_unique_.load() << "/" << rx_highest_seq_.load() << "  used " << commands_used_.load()
     << "  hmi " << (command_listener_->matched_writers() > 0 ? "matched" : "none") << "  | "
     << link::format_status(link_.snapshot());
  return os.str();
}

void RobotAgent::print_summary() const {
  const LoopStats st = loop_->stats();
  YAML::Emitter out;
  out.SetDoublePrecision(6);
  out << YAML::BeginMap << YAML::Key << "robot_agent" << YAML::Value << YAML::BeginMap;
  out << YAML::Key << "session_id" << YAML::Value << session_id_;
  out << YAML::Key << "loop" << YAML::Value << YAML::BeginMap;
  out << YAML::Key << "rate_hz" << YAML::Value << cfg_.base.loop.rate_hz;
  out << YAML::Key << "cycles" << YAML::Value << st.cycles;
  out << YAML::Key << "overruns" << YAML::Value << st.overruns;
  out << YAML::Key << "lateness_us_p50" << YAML::Value << static_cast<double>(st.lateness_ns.quantile(0.5)) / 1e3;
  out << YAML::Key << "lateness_us_p99" << YAML::Value << static_cast<double>(st.lateness_ns.quantile(0.99)) / 1e3;
  out << YAML::Key << "lateness_us_max" << YAML::Value << static_cast<double>(st.lateness_ns.max()) / 1e3;
  out << YAML::Key << "step_us_p99" << YAML::Value << static_cast<double>(st.step_ns.quantile(0.99)) / 1e3;
  out << YAML::EndMap;
  out << YAML::Key << "commands" << YAML::Value << YAML::BeginMap;
  out << YAML::Key << "session_id" << YAML::Value << rx_session_.load();
  out << YAML::Key << "received_unique" << YAML::Value << rx_unique_.load();
  out << YAML::Key << "first_seq" << YAML::Value << rx_first_seq_.load();
  out << YAML::Key << "highest_seq" << YAML::Value << rx_highest_seq_.load();
  out << YAML::Key << "used_by_loop" << YAML::Value << commands_used_.load();
  out << YAML::EndMap;
  out << YAML::Key << "link" << YAML::Value;
  agent::emit_link_report(out, link_.report());
  out << YAML::EndMap << YAML::EndMap;
  std::printf("%s\n", out.c_str());
  if (!options_.summary_file.empty()) {
    std::ofstream f(options_.summary_file);
    f << out.c_str() << "\n";
  }
}

int RobotAgent::run() {
  const auto period_ns = static_cast<std::int64_t>(1e9 / cfg_.base.loop.rate_hz);
  loop_ = std::make_unique<agent::LoopThread>(
      period_ns, cfg_.base.realtime, [this](std::uint64_t c, std::int64_t d) { step(c, d); });
  loop_->start();
  for (const auto& w : loop_->realtime_warnings()) std::fprintf(stderr, "robot_agent: warning: %s\n", w.c_str());

  agent::StatusPrinter status(!options_.quiet, 1.0);
  const std::int64_t start = mono_now_ns();
  const int tick_ms = static_cast<int>(1000.0 / cfg_.base.loop.status_rate_hz);
  for (;;) {
    const int sig = agent::wait_for_shutdown_signal(tick_ms);
    const std::int64_t now = mono_now_ns();
    publish_link_stats();
    status.update(status_line(), now);
    if (sig != 0) break;
    if (options_.duration_s > 0.0 && static_cast<double>(now - start) * 1e-9 >= options_.duration_s) break;
  }
  loop_->stop();
  dds_.reset();  // no listener callbacks after this: the monitor's final summaries are exact
  link_.rx().refresh_arrival_summaries();
  link_.rx().refresh_use_summaries();
  status.finish();
  print_summary();
  return agent::kExitOk;
}

}  // namespace satyrr::robot
