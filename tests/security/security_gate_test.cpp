// Issue 14, secure by default on real hardware: the config gate of both agents (through their
// real config loaders), the `security:` section's checks, and the certificate-date verdicts.
#include "satyrr/agent/security_gate.hpp"

#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "hmi_agent_config.hpp"
#include "robot_config.hpp"
#include "satyrr/common/config_reader.hpp"
#include "satyrr/dds/certificate_validity.hpp"

namespace {

using satyrr::config::ConfigError;

std::string load_robot_error(const std::vector<std::string>& overrides) {
  try {
    satyrr::robot::load_robot_agent_config(SATYRR_CONFIG_DIR "/robot.yaml", overrides);
  } catch (const ConfigError& e) {
    return e.what();
  }
  return "";
}

std::string load_hmi_error(const std::vector<std::string>& overrides) {
  try {
    satyrr::hmi::load_hmi_agent_config(SATYRR_CONFIG_DIR "/hmi.yaml", overrides);
  } catch (const ConfigError& e) {
    return e.what();
  }
  return "";
}

TEST(SecurityGate, when_the_robot_has_real_motors_and_no_security_expect_refusal_naming_why) {
  const std::string e = load_robot_error({"io.motors.backend=real"});
  EXPECT_NE(e.find("security.enabled"), std::string::npos) << e;
  EXPECT_NE(e.find("DDS Security is off"), std::string::npos) << e;
  EXPECT_NE(e.find("real devices (motors)"), std::string::npos) << e;
  EXPECT_NE(e.find("allow_insecure"), std::string::npos) << e;
}

TEST(SecurityGate, when_the_robot_has_a_real_imu_and_no_security_expect_refusal) {
  EXPECT_NE(load_robot_error({"io.imu.backend=real"}).find("real devices (IMU)"),
            std::string::npos);
}

TEST(SecurityGate, when_either_agent_uses_a_two_host_profile_without_security_expect_refusal) {
  const std::string r = load_robot_error({"dds.participant_profile=satyrr_two_host_robot"});
  EXPECT_NE(r.find("'satyrr_two_host_robot' reaches other computers"), std::string::npos) << r;
  const std::string h = load_hmi_error({"dds.participant_profile=satyrr_two_host_hmi"});
  EXPECT_NE(h.find("'satyrr_two_host_hmi' reaches other computers"), std::string::npos) << h;
  // A discovery-server client, or a profile of the user's own, counts as a network profile.
  EXPECT_NE(
      load_robot_error({"dds.participant_profile=satyrr_ds_client_robot"}).find("security.enabled"),
      std::string::npos);
}

TEST(SecurityGate, when_allow_insecure_is_set_expect_acceptance_with_the_warning) {
  const auto c = satyrr::robot::load_robot_agent_config(
      SATYRR_CONFIG_DIR "/robot.yaml", {"io.motors.backend=real", "security.allow_insecure=true",
                                        "safety.balance_start=operator_enable"});
  EXPECT_FALSE(c.base.dds.security.enabled);
  EXPECT_NE(c.base.insecure_warning.find("WITHOUT DDS Security"), std::string::npos)
      << c.base.insecure_warning;
  EXPECT_EQ(satyrr::agent::format_security_status(c.base, 0), "INSECURE (no DDS Security)");
  const auto h = satyrr::hmi::load_hmi_agent_config(
      SATYRR_CONFIG_DIR "/hmi.yaml",
      {"dds.participant_profile=satyrr_two_host_hmi", "security.allow_insecure=true"});
  EXPECT_NE(h.base.insecure_warning.find("reaches other computers"), std::string::npos);
}

TEST(SecurityGate,
     when_one_machine_with_simulated_devices_expect_no_security_needed_and_no_warning) {
  const auto c = satyrr::robot::load_robot_agent_config(SATYRR_CONFIG_DIR "/robot.yaml");
  EXPECT_FALSE(c.base.dds.security.enabled);
  EXPECT_TRUE(c.base.insecure_warning.empty());
  EXPECT_EQ(satyrr::agent::format_security_status(c.base, 0), "");
  const auto h = satyrr::hmi::load_hmi_agent_config(SATYRR_CONFIG_DIR "/hmi.yaml");
  EXPECT_TRUE(h.base.insecure_warning.empty());
}

TEST(SecurityGate, when_security_is_enabled_but_a_file_is_missing_expect_the_key_named) {
  const std::string e =
      load_robot_error({"security.enabled=true", "security.dir=/nonexistent/satyrr"});
  EXPECT_NE(e.find("security.identity_ca: no such file: /nonexistent/satyrr/identity_ca.pem"),
            std::string::npos)
      << e;
}

TEST(SecurityGate, when_enabled_and_allow_insecure_are_both_set_expect_refusal) {
  const std::string e = load_robot_error({"security.enabled=true", "security.allow_insecure=true"});
  EXPECT_NE(e.find("security.allow_insecure: contradicts enabled"), std::string::npos) << e;
}

TEST(SecurityGate, when_enabled_expect_the_builtin_plugins_with_absolute_file_uris) {
  satyrr::dds::SecurityConfig s;
  EXPECT_TRUE(satyrr::dds::security_properties(s).empty());
  s.enabled = true;
  s.identity_ca = "/etc/satyrr/security/identity_ca.pem";
  s.identity_crl = "/etc/satyrr/security/crl.pem";
  const auto p = satyrr::dds::security_properties(s);
  auto value = [&](const std::string& key) {
    for (const auto& [k, v] : p) {
      if (k == key) return v;
    }
    return std::string("(absent)");
  };
  EXPECT_EQ(value("dds.sec.auth.plugin"), "builtin.PKI-DH");
  EXPECT_EQ(value("dds.sec.access.plugin"), "builtin.Access-Permissions");
  EXPECT_EQ(value("dds.sec.crypto.plugin"), "builtin.AES-GCM-GMAC");
  EXPECT_EQ(value("dds.sec.auth.builtin.PKI-DH.identity_ca"),
            "file:///etc/satyrr/security/identity_ca.pem");
  EXPECT_EQ(value("dds.sec.auth.builtin.PKI-DH.identity_crl"),
            "file:///etc/satyrr/security/crl.pem");
  s.identity_crl.clear();
  EXPECT_EQ(
      [&] {
        for (const auto& [k, v] : satyrr::dds::security_properties(s)) {
          if (k == "dds.sec.auth.builtin.PKI-DH.identity_crl") return v;
        }
        return std::string("(absent)");
      }(),
      "(absent)");
}

TEST(CertificateValidity,
     when_the_clock_is_before_not_before_expect_not_yet_valid_named_with_both_dates) {
  const satyrr::dds::CertificateValidity c{"/etc/satyrr/security/identity.pem", 1'800'000'000,
                                           1'900'000'000};
  const auto v = satyrr::dds::check_validity({c}, 0);  // a board without RTC: 1970
  EXPECT_EQ(v.verdict, satyrr::dds::ValidityVerdict::kNotYetValid);
  EXPECT_NE(v.message.find("/etc/satyrr/security/identity.pem is not yet valid"), std::string::npos)
      << v.message;
  EXPECT_NE(v.message.find("2027-01-15T08:00:00Z"), std::string::npos) << v.message;
  EXPECT_NE(v.message.find("1970-01-01T00:00:00Z"), std::string::npos) << v.message;
}

TEST(CertificateValidity, when_past_not_after_expect_expired_and_inside_expect_valid) {
  const satyrr::dds::CertificateValidity c{"id.pem", 1'800'000'000, 1'900'000'000};
  EXPECT_EQ(satyrr::dds::check_validity({c}, 1'900'000'001).verdict,
            satyrr::dds::ValidityVerdict::kExpired);
  const auto ok = satyrr::dds::check_validity({c}, 1'850'000'000);
  EXPECT_EQ(ok.verdict, satyrr::dds::ValidityVerdict::kValid);
  EXPECT_TRUE(ok.message.empty());
}

}  // namespace
