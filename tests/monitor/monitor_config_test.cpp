// The shipped configs of the monitor and of the recording tools load as they are (deploy/config)
// and as packaged (/etc/satyrr: DDS Security on, so loaded here with it off and the source
// tree's profiles, since the test has no bundle), and a tool's security file takes nothing but
// its `security:` section.
#include "monitor_config.hpp"

#include <gtest/gtest.h>

#include <fstream>

#include "satyrr/dds/security_config.hpp"
#include "satyrr/testing/process.hpp"

namespace {

TEST(MonitorConfig, the_demo_and_the_packaged_monitor_configs_load_and_listen_on_this_host_only) {
  const auto demo = satyrr::monitor::load_monitor_config(SATYRR_CONFIG_DIR "/monitor.yaml", {});
  EXPECT_EQ(demo.http.address, "127.0.0.1");
  EXPECT_FALSE(demo.dds.security.enabled);
  const auto packaged = satyrr::monitor::load_monitor_config(
      SATYRR_PACKAGED_ETC "/monitor.yaml",
      {"security.enabled=false",
       "dds.profiles_file=" SATYRR_CONFIG_DIR "/../dds/satyrr_profiles.xml"});
  EXPECT_EQ(packaged.http.address, "127.0.0.1");
  EXPECT_EQ(packaged.http.dygraphs_dir, "/usr/share/javascript/dygraphs");
  EXPECT_EQ(packaged.dds.participant_profile, "satyrr_two_host_hmi");
  EXPECT_EQ(packaged.dds.security.identity_certificate,
            SATYRR_PACKAGED_ETC "/security-monitor/identity.pem");
}

TEST(ToolSecurityConfig, the_recorder_and_replay_files_load_with_their_own_bundle_folders) {
  for (const char* name : {"recorder", "replay"}) {
    SCOPED_TRACE(name);
    const std::string bundle = std::string("security-") + name;
    const auto demo = satyrr::dds::load_security_config_file(
        std::string(SATYRR_CONFIG_DIR "/") + name + ".yaml", {});
    EXPECT_FALSE(demo.enabled);
    const auto packaged = satyrr::dds::load_security_config_file(
        std::string(SATYRR_PACKAGED_ETC "/") + name + ".yaml", {"security.enabled=false"});
    EXPECT_EQ(packaged.identity_certificate,
              std::string(SATYRR_PACKAGED_ETC "/") + bundle + "/identity.pem");
    EXPECT_EQ(packaged.permissions,
              std::string(SATYRR_PACKAGED_ETC "/") + bundle + "/permissions.p7s");
  }
}

TEST(ToolSecurityConfig, an_unknown_key_or_a_missing_bundle_is_a_config_error) {
  const std::string dir = satyrr::testing::make_temp_dir("tool_security_config");
  std::ofstream(dir + "/extra.yaml") << "security:\n  enabled: false\nhttp:\n  port: 1\n";
  EXPECT_THROW(satyrr::dds::load_security_config_file(dir + "/extra.yaml", {}),
               satyrr::config::ConfigError);
  std::ofstream(dir + "/typo.yaml") << "security:\n  enable: true\n";
  EXPECT_THROW(satyrr::dds::load_security_config_file(dir + "/typo.yaml", {}),
               satyrr::config::ConfigError);
  std::ofstream(dir + "/on.yaml") << "security:\n  enabled: true\n  dir: nowhere\n";
  EXPECT_THROW(satyrr::dds::load_security_config_file(dir + "/on.yaml", {}),
               satyrr::config::ConfigError);
}

}  // namespace
