// hmi_agent's status line and exit summary (status thread; allocation is fine here).
#include <yaml-cpp/yaml.h>

#include <bit>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <sstream>

#include "hmi_agent.hpp"
#include "satyrr/agent/link_publishing.hpp"
#include "satyrr/agent/security_gate.hpp"
#include "satyrr/agent/status_line.hpp"
#include "satyrr/agent/wire_report.hpp"
#include "satyrr/common/clock.hpp"
#include "satyrr/link/link_format.hpp"
#include "satyrr/msg_names/msg_names.hpp"

namespace satyrr::hmi {

// One 80-column line (satyrr/agent/status_line.hpp): the robot's state as the HMI sees it;
// the details are on satyrr_monitor and in the exit summary.
std::string HmiAgent::status_line() const {
  agent::StatusLineParts p;
  // The robot this HMI drives (dds.robot_name): only its topics are read and written.
  p.who = "hmi>" + cfg_.base.dds.robot_name;
  if (link_up_.load()) {
    p.state = msg_names::safety_state_name(robot_state_seen_.load());
    p.reason = msg_names::safety_reason_name(robot_reason_seen_.load());
  } else if (edge_->counters().robot_states == 0) {
    p.state = "NO-ROBOT";  // no RobotState of the named robot ever: nothing is armed
  } else {
    p.state = "LINK-DOWN";  // spring kept, no motion commanded
  }
  char detail[48];
  std::snprintf(detail, sizeof detail, "cmd %.2f", last_velocity_cmd_.load());
  p.detail = detail;
  p.hmi_to_robot = agent::peer_link_brief(edge_->robot_link(), mono_now_ns());
  p.robot_to_hmi = agent::brief_of(edge_->link().snapshot());
  if (estop_.load()) p.warnings.emplace_back("E-STOP");
  if (const std::uint32_t f = robot_faults_seen_.load(); f != 0 && link_up_.load()) {
    p.warnings.push_back("FLT " + std::to_string(std::popcount(f)));
  }
  p.warnings.push_back(agent::security_warning(!cfg_.base.insecure_warning.empty(),
                                               edge_->unauthenticated_participants()));
  p.warnings.push_back(agent::compact_wire_warning(edge_->peers(), edge_->deserialise_failures()));
  return agent::compose_status_line(p);
}

void HmiAgent::print_summary() const {
  const LoopStats st = loop_->stats();
  const HmiRxCounters rx = edge_->counters();
  YAML::Emitter out;
  out.SetDoublePrecision(6);
  out << YAML::BeginMap << YAML::Key << "hmi_agent" << YAML::Value << YAML::BeginMap;
  out << YAML::Key << "session_id" << YAML::Value << id_.session_id;
  // The robot it drives, and whether any RobotState of it ever arrived (false: absent).
  out << YAML::Key << "robot_name" << YAML::Value << cfg_.base.dds.robot_name;
  out << YAML::Key << "robot_seen" << YAML::Value << (rx.robot_states > 0);
  out << YAML::Key << "input" << YAML::Value
      << (cfg_.input == InputKind::kScripted ? "scripted" : "devices");
  out << YAML::Key << "loop" << YAML::Value;
  agent::emit_loop_stats(out, st, cfg_.base.loop.rate_hz);
  out << YAML::Key << "commands" << YAML::Value << YAML::BeginMap;
  out << YAML::Key << "sent" << YAML::Value << edge_->commands_sent();
  out << YAML::Key << "robot_received_unique" << YAML::Value << rx.robot_received_unique;
  out << YAML::Key << "robot_first_seq" << YAML::Value << rx.robot_first_seq;
  out << YAML::Key << "robot_highest_seq" << YAML::Value << rx.robot_highest_seq;
  out << YAML::Key << "last_echoed_seq" << YAML::Value << rx.last_echoed_seq;
  out << YAML::Key << "arms_sent" << YAML::Value << arms_sent_.load();
  out << YAML::EndMap;
  out << YAML::Key << "operator_control" << YAML::Value << YAML::BeginMap;
  out << YAML::Key << "checkin_period_s" << YAML::Value << cfg_.op.checkin_period_s;
  out << YAML::Key << "sent" << YAML::Value << operator_controls_sent_;
  out << YAML::Key << "enables_sent" << YAML::Value << enable_count_;
  out << YAML::EndMap;
  out << YAML::Key << "robot_states_received" << YAML::Value << rx.robot_states;
  out << YAML::Key << "robot" << YAML::Value << YAML::BeginMap;
  out << YAML::Key << "sessions_seen" << YAML::Value << rx.robot_sessions_seen;
  out << YAML::Key << "session_id" << YAML::Value << rx.robot_session_id;
  out << YAML::Key << "safety_state" << YAML::Value
      << msg_names::safety_state_name(robot_state_seen_.load());
  out << YAML::Key << "safety_reason" << YAML::Value
      << msg_names::safety_reason_name(robot_reason_seen_.load());
  out << YAML::Key << "position_m" << YAML::Value << robot_position_.load();
  out << YAML::Key << "device_fault_flags" << YAML::Value << robot_faults_seen_.load();
  out << YAML::Key << "device_faults" << YAML::Value
      << msg_names::device_fault_names(robot_faults_seen_.load());
  out << YAML::Key << "link_up_at_exit" << YAML::Value << link_up_.load();
  out << YAML::EndMap;
  if (device_) {
    const auto c = device_->counters();
    out << YAML::Key << "hmi_device" << YAML::Value << YAML::Flow << YAML::BeginMap;
    out << YAML::Key << "received" << YAML::Value << c.received << YAML::Key << "lost"
        << YAML::Value << c.lost;
    out << YAML::Key << "late" << YAML::Value << c.late << YAML::Key << "corrupted" << YAML::Value
        << c.corrupted;
    out << YAML::Key << "rejected" << YAML::Value << c.rejected << YAML::Key << "epochs"
        << YAML::Value << c.epochs;
    out << YAML::Key << "sent" << YAML::Value << c.sent << YAML::EndMap;
  }
  // Force feedback (FORCE_FEEDBACK.md).
  out << YAML::Key << "force_feedback" << YAML::Value << YAML::BeginMap;
  out << YAML::Key << "rendered_samples" << YAML::Value << ff_latency_ns_.count();
  out << YAML::Key << "latency_ms" << YAML::Value << YAML::Flow << YAML::BeginMap;
  out << YAML::Key << "p50" << YAML::Value
      << static_cast<double>(ff_latency_ns_.quantile(0.5)) * 1e-6;
  out << YAML::Key << "p99" << YAML::Value
      << static_cast<double>(ff_latency_ns_.quantile(0.99)) * 1e-6;
  out << YAML::Key << "max" << YAML::Value << static_cast<double>(ff_latency_ns_.max()) * 1e-6
      << YAML::EndMap;
  out << YAML::Key << "max_abs_force_n" << YAML::Value << ff_max_abs_force_n_;
  out << YAML::Key << "max_abs_scaled_estimate_n" << YAML::Value << ff_max_abs_scaled_n_;
  // RMS of rendered - gain x estimate over the steps with the feedback fully ramped in.
  out << YAML::Key << "tracking_rms_n" << YAML::Value
      << (ff_tracking_steps_ > 0
              ? std::sqrt(ff_tracking_sq_sum_ / static_cast<double>(ff_tracking_steps_))
              : 0.0);
  out << YAML::Key << "tracking_steps" << YAML::Value << ff_tracking_steps_;
  out << YAML::Key << "passivity" << YAML::Value
      << (cfg_.setup.core.force_feedback.passivity_control ? "control" : "observe");
  out << YAML::Key << "energy_in_j" << YAML::Value << ff_port_.energy_in_j;
  out << YAML::Key << "energy_out_j" << YAML::Value << ff_port_.energy_out_j;
  out << YAML::Key << "robot_energy_in_j" << YAML::Value << ff_port_.remote_energy_in_j;
  out << YAML::Key << "dissipated_j" << YAML::Value << ff_port_.dissipated_j;
  out << YAML::Key << "observed_energy_j" << YAML::Value << ff_port_.observed_energy_j;
  out << YAML::Key << "min_observed_energy_j" << YAML::Value << ff_min_observed_energy_j_;
  out << YAML::Key << "dissipating_steps" << YAML::Value << ff_dissipating_steps_;
  out << YAML::Key << "rejected_other_session" << YAML::Value << edge_->rejected_feedback();
  out << YAML::EndMap;
  out << YAML::Key << "link" << YAML::Value;
  agent::emit_link_report(out, edge_->link().report());
  // The peer's view of the other direction (its newest LinkStats).
  out << YAML::Key << "robot_link_view" << YAML::Value;
  agent::emit_peer_link(out, edge_->robot_link());
  agent::emit_wire_report(out, edge_->peers(), edge_->deserialise_failures());
  agent::emit_security_report(out, cfg_.base, edge_->unauthenticated_participants());
  out << YAML::EndMap << YAML::EndMap;
  agent::write_summary(out, options_.summary_file);
}

}  // namespace satyrr::hmi
