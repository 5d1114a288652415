#pragma once
// Secure by default on real hardware: an agent on a profile that reaches other computers
// (anything but the single-machine satyrr_loopback* profiles) or with a real device backend
// refuses to start without DDS Security, unless its config says security.allow_insecure:
// true, which is then reported at every start and on the status line.
#include <yaml-cpp/emitter.h>

#include <cstdint>
#include <string>

#include "satyrr/common/config_reader.hpp"
#include "satyrr/dds/security_config.hpp"

namespace satyrr::agent {

struct AgentBaseConfig;

// The profiles that keep both agents on one machine (satyrr_loopback, satyrr_loopback_udp).
// Every other profile, a user's own included, counts as reaching the network.
bool is_single_machine_profile(const std::string& participant_profile);

struct SecurityDecision {
  bool refuse = false;    // may not start: `message` says why
  bool insecure = false;  // starts without DDS Security where it is required (allow_insecure)
  std::string message;    // the refusal, or the warning of an insecure start; empty otherwise
};

// `real_devices`: what real hardware the agent drives ("motors and IMU", "I/O controller"),
// empty for simulated devices only.
SecurityDecision judge_security(const dds::SecurityConfig& security,
                                const std::string& participant_profile,
                                const std::string& real_devices);

// The last step of an agent's config parser: judges `base` and, when refused, throws the
// ConfigError (exit 2) at security.enabled of `root`; an insecure start keeps its warning
// in base.insecure_warning.
void enforce_security(config::ConfigSection& root, AgentBaseConfig& base,
                      const std::string& real_devices);

// At every start: prints base.insecure_warning (if any) on stderr as "<who>: WARNING: ...".
void announce_security(const char* who, const AgentBaseConfig& base);

// Status-line part: "INSECURE (no DDS Security)", "DDS Security" or
// "DDS Security, N peers refused authentication".
std::string format_security_status(const AgentBaseConfig& base,
                                   std::uint64_t unauthenticated_participants);

// Summary: security: {enabled, insecure, unauthenticated_participants}.
void emit_security_report(YAML::Emitter& out, const AgentBaseConfig& base,
                          std::uint64_t unauthenticated_participants);

}  // namespace satyrr::agent
