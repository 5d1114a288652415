// robot_agent's status line and exit summary (status thread; allocation is fine here).
#include <yaml-cpp/yaml.h>

#include <bit>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <sstream>

#include "robot_agent.hpp"
#include "satyrr/agent/link_publishing.hpp"
#include "satyrr/agent/security_gate.hpp"
#include "satyrr/agent/status_line.hpp"
#include "satyrr/agent/wire_report.hpp"
#include "satyrr/common/clock.hpp"
#include "satyrr/link/link_format.hpp"
#include "satyrr/msg_names/msg_names.hpp"

namespace satyrr::robot {
namespace {

const char* state_name(std::uint32_t s) {
  return safety::to_string(static_cast<safety::SafetyState>(s));
}
const char* reason_name(std::uint32_t r) {
  return safety::to_string(static_cast<safety::SafetyReason>(r));
}
constexpr double kRadToDeg = 57.29577951308232;

}  // namespace

// One 80-column line (satyrr/agent/status_line.hpp); the details are on satyrr_monitor and
// in the exit summary.
std::string RobotAgent::status_line(const RobotTelemetry& t) const {
  agent::StatusLineParts p;
  p.who = "robot " + cfg_.base.dds.robot_name;
  p.state = state_name(t.safety_state);
  p.reason = reason_name(t.safety_reason);
  char detail[48];
  std::snprintf(detail, sizeof detail, "v %.2f/%.2f", t.velocity_mps, t.velocity_des_mps);
  p.detail = detail;
  p.hmi_to_robot = agent::brief_of(edge_->link().snapshot());
  p.robot_to_hmi = agent::peer_link_brief(edge_->hmi_link(), mono_now_ns());
  if (t.device_faults != 0)
    p.warnings.push_back("FLT " + std::to_string(std::popcount(t.device_faults)));
  // Why arming is refused (SAFETY.md): no compatible HMI (protocol peers), the e-stop latch
  // cannot be saved, the operator's check-in lost; the full reason is in the summary.
  switch (static_cast<safety::SafetyReason>(t.command_status)) {
    case safety::SafetyReason::kNoCompatibleHmi:
      p.warnings.emplace_back("ARM-REFUSED");
      break;
    case safety::SafetyReason::kLatchSaveFailed:
      p.warnings.emplace_back("ARM-REFUSED latch-save");
      break;
    case safety::SafetyReason::kOperatorCheckinLost:
      p.warnings.emplace_back("ARM-REFUSED checkin");
      break;
    case safety::SafetyReason::kNotEnabled:
      p.warnings.emplace_back("WAIT-ENABLE");
      break;
    default:
      break;
  }
  const std::uint64_t rejected = t.rejected_foreign_writer + t.rejected_implausible_seq +
                                 t.rejected_operator_control + t.rejected_link_stats;
  if (rejected != 0)
    p.warnings.push_back("REJ " + std::to_string(rejected));  // per kind in the summary
  p.warnings.push_back(agent::security_warning(!cfg_.base.insecure_warning.empty(),
                                               edge_->unauthenticated_participants()));
  p.warnings.push_back(agent::compact_wire_warning(edge_->peers(), edge_->deserialise_failures()));
  return agent::compose_status_line(p);
}

void RobotAgent::print_summary(const RobotTelemetry& t, const RobotTelemetry& end,
                               const ShutdownReport& shutdown) const {
  const LoopStats st = loop_->stats();
  YAML::Emitter out;
  out.SetDoublePrecision(6);
  out << YAML::BeginMap << YAML::Key << "robot_agent" << YAML::Value << YAML::BeginMap;
  out << YAML::Key << "session_id" << YAML::Value << id_.session_id;
  out << YAML::Key << "robot_name" << YAML::Value << cfg_.base.dds.robot_name;
  out << YAML::Key << "devices" << YAML::Value << devices_->description();
  // Wall clock at t_s = 0 of the times below (to align them with other hosts' logs).
  out << YAML::Key << "start_realtime_ns" << YAML::Value << id_.start_realtime_ns;
  out << YAML::Key << "loop" << YAML::Value;
  agent::emit_loop_stats(out, st, cfg_.base.loop.rate_hz);
  const CommandCounts c = edge_->command_counts();
  out << YAML::Key << "commands" << YAML::Value << YAML::BeginMap;
  out << YAML::Key << "session_id" << YAML::Value << c.session_id;
  out << YAML::Key << "received_unique" << YAML::Value << c.received_unique;
  out << YAML::Key << "first_seq" << YAML::Value << c.first_seq;
  out << YAML::Key << "highest_seq" << YAML::Value << c.highest_seq;
  out << YAML::Key << "used_by_loop" << YAML::Value << c.used_by_loop;
  out << YAML::Key << "operator_controls_received" << YAML::Value
      << edge_->operator_controls_received();
  out << YAML::EndMap;
  out << YAML::Key << "safety" << YAML::Value << YAML::BeginMap;
  out << YAML::Key << "state" << YAML::Value << state_name(t.safety_state);
  out << YAML::Key << "reason" << YAML::Value << reason_name(t.safety_reason);
  out << YAML::Key << "command_status" << YAML::Value << reason_name(t.command_status);
  out << YAML::Key << "motors_damped" << YAML::Value << t.motors_damped;
  out << YAML::Key << "controller_session_id" << YAML::Value << t.controller_session_id;
  out << YAML::Key << "rejected_foreign_commands" << YAML::Value << t.rejected_foreign_commands;
  out << YAML::Key << "rejected_foreign_writer" << YAML::Value << t.rejected_foreign_writer;
  out << YAML::Key << "rejected_implausible_seq" << YAML::Value << t.rejected_implausible_seq;
  out << YAML::Key << "rejected_operator_control" << YAML::Value << t.rejected_operator_control;
  out << YAML::Key << "rejected_link_stats" << YAML::Value << t.rejected_link_stats;
  out << YAML::Key << "device_fault_flags" << YAML::Value << t.device_faults;
  out << YAML::Key << "device_faults" << YAML::Value
      << msg_names::device_fault_names(t.device_faults);
  out << YAML::Key << "estop_latched_hmi" << YAML::Value << t.latch.hmi;
  out << YAML::Key << "estop_latched_local" << YAML::Value << t.latch.local;
  out << YAML::Key << "transitions" << YAML::Value;
  const auto emit_transitions = [&](std::size_t from, std::size_t to) {
    out << YAML::BeginSeq;
    for (std::size_t i = from; i < to && i < transition_log_.size(); ++i) {
      const auto& tr = transition_log_[i];
      out << YAML::Flow << YAML::BeginMap;
      out << YAML::Key << "t_s" << YAML::Value << static_cast<double>(tr.loop_time_ns) * 1e-9;
      out << YAML::Key << "state" << YAML::Value << state_name(tr.state);
      out << YAML::Key << "reason" << YAML::Value << reason_name(tr.reason);
      out << YAML::Key << "velocity_mps" << YAML::Value << tr.velocity_mps;
      out << YAML::EndMap;
    }
    out << YAML::EndSeq;
  };
  emit_transitions(0, shutdown.first_transition);
  out << YAML::EndMap;
  // Settle then cut at shutdown (after the outcome above): stop, lower, damp.
  out << YAML::Key << "shutdown" << YAML::Value << YAML::BeginMap;
  out << YAML::Key << "settled" << YAML::Value << shutdown.settled;
  out << YAML::Key << "duration_s" << YAML::Value << shutdown.duration_s;
  out << YAML::Key << "state" << YAML::Value << state_name(end.safety_state);
  out << YAML::Key << "reason" << YAML::Value << reason_name(end.safety_reason);
  out << YAML::Key << "motors_damped" << YAML::Value << end.motors_damped;
  out << YAML::Key << "fell_before_damped" << YAML::Value
      << (end.fell_balancing && !t.fell_balancing);
  out << YAML::Key << "height_m" << YAML::Value << end.height_m;
  out << YAML::Key << "final_velocity_mps" << YAML::Value << end.velocity_mps;
  out << YAML::Key << "transitions" << YAML::Value;
  emit_transitions(shutdown.first_transition, transition_log_.size());
  out << YAML::EndMap;
  out << YAML::Key << "balance" << YAML::Value << YAML::BeginMap;
  out << YAML::Key << "max_abs_pitch_deg" << YAML::Value << t.max_abs_pitch_rad * kRadToDeg;
  if (devices_->simulation() != nullptr) {
    out << YAML::Key << "max_abs_true_pitch_deg" << YAML::Value
        << t.max_abs_true_pitch_rad * kRadToDeg;
  }
  out << YAML::Key << "fell" << YAML::Value << t.fell;
  out << YAML::Key << "final_velocity_mps" << YAML::Value << t.velocity_mps;
  out << YAML::Key << "distance_m" << YAML::Value << t.position_m;
  out << YAML::Key << "final_yaw_rad" << YAML::Value << t.yaw_rad;
  out << YAML::EndMap;
  // Force feedback (FORCE_FEEDBACK.md): samples published, the robot port's energies.
  {
    passivity::PortEnergies e{};
    port_slot_.read(e);
    out << YAML::Key << "force_feedback" << YAML::Value << YAML::BeginMap;
    out << YAML::Key << "enabled" << YAML::Value << cfg_.force_feedback.enabled;
    out << YAML::Key << "rate_hz" << YAML::Value << cfg_.force_feedback.rate_hz;
    out << YAML::Key << "published" << YAML::Value << ff_published_;
    out << YAML::Key << "energy_in_j" << YAML::Value << e.energy_in_j;
    out << YAML::Key << "energy_out_j" << YAML::Value << e.energy_out_j;
    out << YAML::Key << "hmi_energy_in_j" << YAML::Value << e.remote_energy_in_j;
    out << YAML::Key << "observed_energy_j" << YAML::Value << e.observed_energy_j;
    out << YAML::EndMap;
  }
  out << YAML::Key << "link" << YAML::Value;
  agent::emit_link_report(out, edge_->link().report());
  // The peer's view of the other direction (its newest LinkStats).
  out << YAML::Key << "hmi_link_view" << YAML::Value;
  agent::emit_peer_link(out, edge_->hmi_link());
  agent::emit_wire_report(out, edge_->peers(), edge_->deserialise_failures());
  agent::emit_security_report(out, cfg_.base, edge_->unauthenticated_participants());
  out << YAML::EndMap << YAML::EndMap;
  agent::write_summary(out, options_.summary_file);
}

}  // namespace satyrr::robot
