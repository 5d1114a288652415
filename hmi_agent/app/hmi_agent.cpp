#include "hmi_agent.hpp"

#include <yaml-cpp/yaml.h>

#include <cstdio>
#include <fstream>
#include <sstream>

#include "satyrr/agent/process.hpp"
#include "satyrr/agent/status_printer.hpp"
#include "satyrr/common/clock.hpp"

namespace satyrr::hmi {
namespace msg = satyrr::msg;

HmiAgent::HmiAgent(HmiAgentConfig cfg, agent::AgentOptions options)
    : cfg_(std::move(cfg)), options_(std::move(options)), session_id_(agent::new_session_id()) {
  dds_ = std::make_unique<dds::Participant>(cfg_.base.dds, "satyrr_hmi_agent", 1);
  auto* cmd_topic = dds_->topic("satyrr/teleop_command",
                                eprosima::fastdds::dds::TypeSupport(new msg::TeleopCommandPubSubType()));
  auto* state_topic = dds_->topic("satyrr/robot_state",
                                  eprosima::fastdds::dds::TypeSupport(new msg::RobotStatePubSubType()));
  command_writer_ = dds_->writer(cmd_topic, "command_writer");
  state_listener_ = std::make_unique<dds::SampleListener<msg::RobotState>>(
      [this](const msg::RobotState& m, std::int64_t rx) { on_robot_state(m, rx); });
  dds_->reader(state_topic, "state_reader", state_listener_.get());
}

HmiAgent::~HmiAgent() {
  if (loop_) loop_->stop();
  dds_.reset();
}

// DDS listener thread.
void HmiAgent::on_robot_state(const msg::RobotState& m, std::int64_t rx_realtime_ns) {
  states_received_.fetch_add(1, std::memory_order_relaxed);
  robot_session_.store(m.header().session_id(), std::memory_order_relaxed);
  const auto& e = m.echo();
  if (!e.valid() || e.session_id() != session_id_) return;
  robot_rx_count_.store(m.cmd_received_count(), std::memory_order_relaxed);
  robot_rx_first_.store(m.cmd_first_seq(), std::memory_order_relaxed);
  robot_rx_highest_.store(m.cmd_highest_seq(), std::memory_order_relaxed);
  echoed_seq_.store(e.seq(), std::memory_order_relaxed);
  // t1 our send, t2 robot receive, t3 robot send, t4 our receive.
  const std::int64_t rtt = (rx_realtime_ns - e.send_stamp_realtime_ns()) -
                           (m.header().send_stamp_realtime_ns() - e.receive_stamp_realtime_ns());
  last_rtt_ns_.store(rtt, std::memory_order_relaxed);
}

// Loop thread.
void HmiAgent::step(std::uint64_t /*cycle*/, std::int64_t deadline_mono_ns) {
  if (loop_start_mono_ns_ == 0) loop_start_mono_ns_ = deadline_mono_ns;
  const double t_s = static_cast<double>(deadline_mono_ns - loop_start_mono_ns_) * 1e-9;
  const ScriptOutput out = evaluate(cfg_.script, t_s);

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
  os << "  states " << states_received_.load() << "  rtt ";
  const auto rtt = last_rtt_ns_.load();
  if (rtt >= 0) os << static_cast<double>(rtt) * 1e-6 << " ms"; else os << "-";
  os << "  overruns " << loop_->overruns();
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
    status.update(status_line(), now);
    if (sig != 0) break;
    if (options_.duration_s > 0.0 && static_cast<double>(now - start) * 1e-9 >= options_.duration_s) break;
  }
  loop_->stop();
  status.finish();
  print_summary();
  return agent::kExitOk;
}

}  // namespace satyrr::hmi
