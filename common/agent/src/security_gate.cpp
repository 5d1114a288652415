#include "satyrr/agent/security_gate.hpp"

#include <cstdio>

#include "satyrr/agent/agent_config.hpp"

namespace satyrr::agent {

bool is_single_machine_profile(const std::string& participant_profile) {
  return participant_profile == "satyrr_loopback" || participant_profile == "satyrr_loopback_udp";
}

SecurityDecision judge_security(const dds::SecurityConfig& security,
                                const std::string& participant_profile,
                                const std::string& real_devices) {
  SecurityDecision d;
  if (security.enabled) return d;
  std::string where;
  if (!is_single_machine_profile(participant_profile)) {
    where = "DDS profile '" + participant_profile + "' reaches other computers";
  }
  if (!real_devices.empty())
    where += (where.empty() ? "" : " and ") + ("real devices (" + real_devices + ")");
  if (where.empty())
    return d;  // one machine, simulated devices: nothing to protect from the network
  if (security.allow_insecure) {
    d.insecure = true;
    d.message = "running WITHOUT DDS Security (security.allow_insecure: true) although the " +
                where + ": anyone on the network can command the robot and clear its e-stop";
    return d;
  }
  d.refuse = true;
  d.message = "DDS Security is off but the " + where +
              ": provision certificates (deploy/security/satyrr-pki, DEPLOYMENT.md) and set "
              "security.enabled: "
              "true, or set security.allow_insecure: true to run without it";
  return d;
}

void enforce_security(config::ConfigSection& root, AgentBaseConfig& base,
                      const std::string& real_devices) {
  const SecurityDecision d =
      judge_security(base.dds.security, base.dds.participant_profile, real_devices);
  if (d.refuse) root.section("security").fail("enabled", d.message);
  base.insecure_warning = d.insecure ? d.message : std::string();
}

void announce_security(const char* who, const AgentBaseConfig& base) {
  if (!base.insecure_warning.empty())
    std::fprintf(stderr, "%s: WARNING: %s\n", who, base.insecure_warning.c_str());
}

std::string format_security_status(const AgentBaseConfig& base,
                                   std::uint64_t unauthenticated_participants) {
  if (!base.insecure_warning.empty()) return "INSECURE (no DDS Security)";
  if (!base.dds.security.enabled) return "";
  if (unauthenticated_participants == 0) return "DDS Security";
  return "DDS Security, " + std::to_string(unauthenticated_participants) +
         " peers refused authentication";
}

void emit_security_report(YAML::Emitter& out, const AgentBaseConfig& base,
                          std::uint64_t unauthenticated_participants) {
  out << YAML::Key << "security" << YAML::Value << YAML::BeginMap;
  out << YAML::Key << "enabled" << YAML::Value << base.dds.security.enabled;
  out << YAML::Key << "insecure" << YAML::Value << !base.insecure_warning.empty();
  out << YAML::Key << "unauthenticated_participants" << YAML::Value << unauthenticated_participants;
  out << YAML::EndMap;
}

}  // namespace satyrr::agent
