#pragma once
// DDS Security of an agent (the `security:` section of its YAML config): the files of Fast DDS
// 2.9's builtin plugins (PKI-DH authentication, Access-Permissions, AES-GCM-GMAC crypto) as
// made by deploy/security/satyrr-pki, or none. Whether an agent may run without it is
// decided by satyrr::agent::judge_security (agent/security_gate.hpp).
#include <string>
#include <utility>
#include <vector>

#include "satyrr/common/config_reader.hpp"

namespace satyrr::dds {

struct SecurityConfig {
  bool enabled = false;
  // Run without DDS Security on a two-host profile or with real devices (logged at every
  // start, shown on the status line). Never together with enabled.
  bool allow_insecure = false;
  // Absolute paths (resolved against `dir`, itself against the config file's folder).
  std::string identity_ca;           // identity CA certificate (PEM)
  std::string identity_certificate;  // this host's certificate, signed by the identity CA
  std::string private_key;           // its key (PEM, unencrypted, mode 0600)
  std::string identity_crl;          // certificate revocation list of the identity CA; empty: none
  std::string permissions_ca;        // permissions CA certificate
  std::string governance;            // governance document, S/MIME-signed by the permissions CA
  std::string permissions;           // this host's permissions, S/MIME-signed by the permissions CA
  // A certificate not yet valid at start (clock not set at boot): wait up to this long for
  // the clock, saying so, then fail (exit 1).
  double clock_wait_s = 300.0;
};

// `config_dir` is the folder of the YAML file. When enabled, every file must be a readable
// regular file (a ConfigError naming the key otherwise).
SecurityConfig parse_security_config(config::ConfigSection s, const std::string& config_dir);

// The YAML file of a tool that needs only its DDS Security identity (satyrr_record: the
// "recorder" identity, satyrr_bag replay: "replay"; deploy/config/recorder.yaml, replay.yaml):
// a `security:` section as the agents have it and nothing else, with command-line overrides
// ("security.dir=..."). ConfigError (file:line: key) on an unknown key or a bad value.
SecurityConfig load_security_config_file(const std::string& path,
                                         const std::vector<std::string>& overrides);

// The Fast DDS participant properties of an enabled config (dds.sec.*, values as file:// URIs of
// absolute paths); empty when disabled.
std::vector<std::pair<std::string, std::string>> security_properties(const SecurityConfig& c);

}  // namespace satyrr::dds
