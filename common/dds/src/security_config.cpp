#include "satyrr/dds/security_config.hpp"

#include <unistd.h>

#include <filesystem>

namespace satyrr::dds {
namespace {

std::string resolve(const std::string& dir, const std::string& p) {
  std::filesystem::path path(p);
  if (path.is_relative()) path = std::filesystem::path(dir) / path;
  // Absolute: Fast DDS takes file:// URIs and does not resolve relative paths.
  return std::filesystem::absolute(path).lexically_normal().string();
}

// A file the agent will hand Fast DDS: a readable regular file, else a ConfigError at `key`.
std::string security_file(config::ConfigSection& s, const std::string& key, const std::string& dir,
                          const std::string& default_name, bool enabled) {
  const std::string name = s.string(key, default_name);
  if (name.empty()) return name;
  const std::string path = resolve(dir, name);
  if (!enabled) return path;
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec)) s.fail(key, "no such file: " + path);
  if (::access(path.c_str(), R_OK) != 0) s.fail(key, "not readable by this user: " + path);
  return path;
}

}  // namespace

SecurityConfig parse_security_config(config::ConfigSection s, const std::string& config_dir) {
  SecurityConfig c;
  c.enabled = s.boolean("enabled", c.enabled);
  c.allow_insecure = s.boolean("allow_insecure", c.allow_insecure);
  if (c.enabled && c.allow_insecure) {
    s.fail("allow_insecure",
           "contradicts enabled: true (allow_insecure is for running without DDS Security)");
  }
  // The bundle folder that satyrr-pki export writes; each file defaults to its name there.
  const std::string dir = resolve(config_dir, s.string("dir", "security"));
  c.identity_ca = security_file(s, "identity_ca", dir, "identity_ca.pem", c.enabled);
  c.identity_certificate = security_file(s, "identity_certificate", dir, "identity.pem", c.enabled);
  c.private_key = security_file(s, "private_key", dir, "identity.key", c.enabled);
  c.identity_crl = security_file(s, "identity_crl", dir, "crl.pem", c.enabled);
  c.permissions_ca = security_file(s, "permissions_ca", dir, "permissions_ca.pem", c.enabled);
  c.governance = security_file(s, "governance", dir, "governance.p7s", c.enabled);
  c.permissions = security_file(s, "permissions", dir, "permissions.p7s", c.enabled);
  c.clock_wait_s = s.number("clock_wait_s", c.clock_wait_s, config::Range::closed(0.0, 3600.0));
  s.finish();
  return c;
}

SecurityConfig load_security_config_file(const std::string& path,
                                         const std::vector<std::string>& overrides) {
  config::ConfigSection root = config::ConfigSection::load_file(path, overrides);
  const auto parent = std::filesystem::path(root.file()).parent_path();
  SecurityConfig c =
      parse_security_config(root.section("security"), parent.empty() ? "." : parent.string());
  root.finish();
  return c;
}

std::vector<std::pair<std::string, std::string>> security_properties(const SecurityConfig& c) {
  if (!c.enabled) return {};
  const auto uri = [](const std::string& path) { return "file://" + path; };  // file:///etc/...
  std::vector<std::pair<std::string, std::string>> p = {
      {"dds.sec.auth.plugin", "builtin.PKI-DH"},
      {"dds.sec.auth.builtin.PKI-DH.identity_ca", uri(c.identity_ca)},
      {"dds.sec.auth.builtin.PKI-DH.identity_certificate", uri(c.identity_certificate)},
      {"dds.sec.auth.builtin.PKI-DH.private_key", uri(c.private_key)},
      {"dds.sec.access.plugin", "builtin.Access-Permissions"},
      {"dds.sec.access.builtin.Access-Permissions.permissions_ca", uri(c.permissions_ca)},
      {"dds.sec.access.builtin.Access-Permissions.governance", uri(c.governance)},
      {"dds.sec.access.builtin.Access-Permissions.permissions", uri(c.permissions)},
      {"dds.sec.crypto.plugin", "builtin.AES-GCM-GMAC"},
  };
  if (!c.identity_crl.empty())
    p.emplace_back("dds.sec.auth.builtin.PKI-DH.identity_crl", uri(c.identity_crl));
  return p;
}

}  // namespace satyrr::dds
