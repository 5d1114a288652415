// hmi_agent's status line and exit summary (status thread; allocation is fine here).
#include <yaml-cpp/yaml.h>

#include <cstdio>
#include <fstream>
#include <sstream>

#include "hmi_agent.hpp"
#include "satyrr/agent/link_publishing.hpp"
#include "satyrr/link/link_format.hpp"
#include "satyrr/robot/safety/safety_state.hpp"

namespace satyrr::hmi {
namespace {

const char* robot_state_name(std::uint32_t s) {
  return robot::safety::to_string(static_cast<robot::safety::SafetyState>(s));
}
const char* robot_reason_name(std::uint32_t r) {
  return robot::safety::to_string(static_cast<robot::safety::SafetyReason>(r));
}

}  // namespace

std::string HmiAgent::status_line() const {
  std::ostringstream os;
  os.setf(std::ios::fixed);
  os.precision(2);
  os << "hmi ";
  if (link_up_.load()) {
    os << "robot " << robot_state_name(robot_state_seen_.load()) << " (" << robot_reason_name(robot_reason_seen_.load())
       << ") x " << robot_position_.load() << " m";
  } else {
    os << "LINK DOWN (spring kept, no motion commanded)";
  }
  if (estop_.load()) os << "  E-STOP";
  os << "  cmd v " << last_velocity_cmd_.load() << " m/s  sent " << command_seq_.load() << "  robot rx "
     << robot_rx_count_.load() << "  overruns " << loop_->overruns() << "  | " << link::format_status(link_.snapshot());
  return os.str();
}

void HmiAgent::print_summary() const {
  const LoopStats st = loop_->stats();
  YAML::Emitter out;
  out.SetDoublePrecision(6);
  out << YAML::BeginMap << YAML::Key << "hmi_agent" << YAML::Value << YAML::BeginMap;
  out << YAML::Key << "session_id" << YAML::Value << session_id_;
  out << YAML::Key << "input" << YAML::Value << (cfg_.input == InputKind::kScripted ? "scripted" : "devices");
  out << YAML::Key << "loop" << YAML::Value;
  agent::emit_loop_stats(out, st, cfg_.base.loop.rate_hz);
  out << YAML::Key << "commands" << YAML::Value << YAML::BeginMap;
  out << YAML::Key << "sent" << YAML::Value << command_seq_.load();
  out << YAML::Key << "robot_received_unique" << YAML::Value << robot_rx_count_.load();
  out << YAML::Key << "robot_first_seq" << YAML::Value << robot_rx_first_.load();
  out << YAML::Key << "robot_highest_seq" << YAML::Value << robot_rx_highest_.load();
  out << YAML::Key << "last_echoed_seq" << YAML::Value << echoed_seq_.load();
  out << YAML::Key << "arms_sent" << YAML::Value << arms_sent_.load();
  out << YAML::EndMap;
  out << YAML::Key << "robot_states_received" << YAML::Value << states_received_.load();
  out << YAML::Key << "robot" << YAML::Value << YAML::BeginMap;
  out << YAML::Key << "sessions_seen" << YAML::Value << robot_sessions_seen_.load();
  out << YAML::Key << "session_id" << YAML::Value << robot_session_.load();
  out << YAML::Key << "safety_state" << YAML::Value << robot_state_name(robot_state_seen_.load());
  out << YAML::Key << "safety_reason" << YAML::Value << robot_reason_name(robot_reason_seen_.load());
  out << YAML::Key << "position_m" << YAML::Value << robot_position_.load();
  out << YAML::Key << "link_up_at_exit" << YAML::Value << link_up_.load();
  out << YAML::EndMap;
  if (device_) {
    const auto c = device_->counters();
    out << YAML::Key << "hmi_device" << YAML::Value << YAML::Flow << YAML::BeginMap;
    out << YAML::Key << "received" << YAML::Value << c.received << YAML::Key << "lost" << YAML::Value << c.lost;
    out << YAML::Key << "late" << YAML::Value << c.late << YAML::Key << "corrupted" << YAML::Value << c.corrupted;
    out << YAML::Key << "sent" << YAML::Value << c.sent << YAML::EndMap;
  }
  out << YAML::Key << "link" << YAML::Value;
  agent::emit_link_report(out, link_.report());
  out << YAML::EndMap << YAML::EndMap;
  agent::write_summary(out, options_.summary_file);
}

}  // namespace satyrr::hmi
