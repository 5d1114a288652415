#include "hmi_agent.hpp"

#include <yaml-cpp/yaml.h>

#include <cstdio>
#include <fstream>
#include <sstream>

#include "satyrr/agent/link_publishing.hpp"
#include "satyrr/agent/process.hpp"
#include "satyrr/agent/status_printer.hpp"
#include "satyrr/common/clock.hpp"
#include "satyrr/link/link_format.hpp"

namespace satyrr::hmi {
namespace msg = satyrr::msg;

HmiAgent::HmiAgent(HmiAgentConfig cfg, agent::AgentOptions options)
    : cfg_(std::move(cfg)),
      options_(std::move(options)),
      session_id_(agent::new_session_id()),
      link_(cfg_.base.link, link::LinkSide::kHmi, session_id_) {
  dds_ = std::make_unique<dds::Participant>(cfg_.base.dds, "satyrr_hmi_agent", 1);
  auto* cmd_topic = dds_->topic("satyrr/teleop_command",
                                eprosima::fastdds::dds::TypeSupport(new msg::TeleopCommandPubSubType()));
  auto* state_topic = dds_->topic("satyrr/robot_state",
                                  eprosima::fastdds::dds::TypeSupport(new msg::RobotStatePubSubType()));
  command_writer_ = dds_->writer(cmd_topic, "command_writer");
  state_listener_ = std::make_unique<dds::SampleListener<msg::RobotState>>(
      [this](const msg::RobotState& m, std::int64_t rx) { on_robot_state(m, rx); });
  dds_->reader(state_topic, "state_reader", state_listener_.get());
  auto* link_topic = dds_->topic("satyrr/link_stats",
                                 eprosima::fastdds::dds::TypeSupport(new msg::LinkStatsPubSubType()));
  link_writer_ = dds_->writer(link_topic, "link_stats_writer");
  // The robot's LinkStats are for operators and logs (the HMI's own monitor is local).
  link_listener_ = std::make_unique<dds::SampleListener<msg::LinkStats>>([](const msg::LinkStats&, std::int64_t) {});
  dds_->reader(link_topic, "link_stats_reader", link_listener_.get());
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

// Status thread.
void HmiAgent::publish_link_stats() {
  link_.note_deadline_missed(state_listener_->deadline_missed());
  link_.note_liveliness_lost(state_listener_->liveliness_lost());
  agent::fill_link_stats(link_.snapshot(), link_msg_);
  auto& h = link_msg_.header();
  h.session_id(session_id_);
  h.seq(++link_seq_);
  const std::int64_t now = realtime_now_ns();
  h.sample_stamp_realtime_ns(now);
  h.send_stamp_realtime_ns(now);
  link_writer_->write(&link_msg_);
}

// Loop thread.
void HmiAgent::step(std::uint64_t /*cycle*/, std::int64_t deadline_mono_ns) {
  if (loop_start_mono_ns_ == 0) loop_start_mono_ns_ = deadline_mono_ns;
  const double t_s = static_cast<double>(deadline_mono_ns - loop_start_mono_ns_) * 1e-9;
  const ScriptOutput out = evaluate(cfg_.script, t_s);
  const std::uint64_t writes = state_slot_.read(robot_);
  if (writes > 0) link_.rx().on_use(writes, robot_.receive_mono_ns, mono_now_ns());

  command_msg_.mode(msg::COMMAND_MODE_VELOCITY);
  command_msg_.source(msg::INPUT_SOURCE_SCRIPTED);
  command_msg_.forward_velocity_mps(out.forward_velocity_mps);
  command_msg_.yaw_rate_radps(out.yaw_rate_radps);
  command_msg_.tilt_des_rad(0.0);
  command_msg_.tilt_des_rate_radps(0.0);
  command_msg_.tilt_des_accel_radps2(0.0);
  command_msg_.arm_request(false);

  auto& h = command_msg_.header();
  h.session_id(session_id_);
  h.seq(command_seq_.load(std::memory_order_relaxed) + 1);
  const std::int64_t now_rt = realtime_now_ns();
  h.sample_stamp_realtime_ns(now_rt);
  h.send_stamp_realtime_ns(now_rt);
  command_writer_->write(&command_msg_);
  command_seq_.store(h.seq(), std::memory_order_relaxed);
}

std::string HmiAgent::status_line() const {
  std::ostringstream os;
  const auto sent = command_seq_.load();
  const auto rx = robot_rx_count_.load();
  const auto first = robot_rx_first_.load();
  const auto hi = robot_rx_highest_.load();
  const auto span = hi >= first && first > 0 ? hi - first + 1 : 0;
  os.setf(std::ios::fixed);
  os.precision(2);
  os << "hmi  sent " << sent << "  robot rx " << rx << "/" << span;
  if (span > 0) os << " (" << 100.0 * rx / span << " %)";
  os << "  overruns " << loop_->overruns() << "  | " << link::format_status(link_.snapshot());
  return os.str();
}

void HmiAgent::print_summary() const {
  const LoopStats st = loop_->stats();
  YAML::Emitter out;
  out.SetDoublePrecision(6);
  out << YAML::BeginMap << YAML::Key << "hmi_agent" << YAML::Value << YAML::BeginMap;
  out << YAML::Key << "session_id" << YAML::Value << session_id_;
  out << YAML::Key << "loop" << YAML::Value << YAML::BeginMap;
  out << YAML::Key << "rate_hz" << YAML::Value << cfg_.base.loop.rate_hz;
  out << YAML::Key << "cycles" << YAML::Value << st.cycles;
  out << YAML::Key << "overruns" << YAML::Value << st.overruns;
  out << YAML::Key << "lateness_us_p50" << YAML::Value << static_cast<double>(st.lateness_ns.quantile(0.5)) / 1e3;
  out << YAML::Key << "lateness_us_p99" << YAML::Value << static_cast<double>(st.lateness_ns.quantile(0.99)) / 1e3;
  out << YAML::Key << "lateness_us_max" << YAML::Value << static_cast<double>(st.lateness_ns.max()) / 1e3;
  out << YAML::EndMap;
  out << YAML::Key << "commands" << YAML::Value << YAML::BeginMap;
  out << YAML::Key << "sent" << YAML::Value << command_seq_.load();
  out << YAML::Key << "robot_received_unique" << YAML::Value << robot_rx_count_.load();
  out << YAML::Key << "robot_first_seq" << YAML::Value << robot_rx_first_.load();
  out << YAML::Key << "robot_highest_seq" << YAML::Value << robot_rx_highest_.load();
  out << YAML::Key << "last_echoed_seq" << YAML::Value << echoed_seq_.load();
  out << YAML::EndMap;
  out << YAML::Key << "robot_states_received" << YAML::Value << states_received_.load();
  out << YAML::Key << "link" << YAML::Value;
  agent::emit_link_report(out, link_.report());
  out << YAML::EndMap << YAML::EndMap;
  std::printf("%s\n", out.c_str());
  if (!options_.summary_file.empty()) {
    std::ofstream f(options_.summary_file);
    f << out.c_str() << "\n";
  }
}

int HmiAgent::run() {
  const auto period_ns = static_cast<std::int64_t>(1e9 / cfg_.base.loop.rate_hz);
  loop_ = std::make_unique<agent::LoopThread>(
      period_ns, cfg_.base.realtime, [this](std::uint64_t c, std::int64_t d) { step(c, d); });
  loop_->start();
  for (const auto& w : loop_->realtime_warnings()) std::fprintf(stderr, "hmi_agent: warning: %s\n", w.c_str());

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
  link_.refresh_echo_summaries();
  status.finish();
  print_summary();
  return agent::kExitOk;
}

}  // namespace satyrr::hmi
