// Malformed configs: each must stop the agent with exit status 2 and a message naming the
// file, the line and the key, before any DDS entity exists (checked by a DDS participant
// that watches the domain for the agent's participant).
#include <fastdds/dds/domain/DomainParticipant.hpp>
#include <fastdds/dds/domain/DomainParticipantFactory.hpp>
#include <fastdds/dds/domain/DomainParticipantListener.hpp>
#include <gtest/gtest.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <filesystem>
#include <thread>

#include "satyrr/testing/process.hpp"

namespace {

namespace fdds = eprosima::fastdds::dds;
using satyrr::testing::ChildProcess;

class DiscoveryCounter : public fdds::DomainParticipantListener {
 public:
  void on_participant_discovery(fdds::DomainParticipant*,
                                eprosima::fastrtps::rtps::ParticipantDiscoveryInfo&& info) override {
    if (info.status == eprosima::fastrtps::rtps::ParticipantDiscoveryInfo::DISCOVERED_PARTICIPANT) ++count;
  }
  std::atomic<int> count{0};
};

// A copy of deploy/config and deploy/dds in the test's folder: the bad configs sit beside
// the real ones, so their relative paths (model file, profiles) resolve as in production.
std::string copy_deploy_tree(const std::string& dir) {
  namespace fs = std::filesystem;
  fs::copy(SATYRR_CONFIG_DIR, dir + "/config", fs::copy_options::recursive);
  fs::copy(fs::path(SATYRR_PROFILES_FILE).parent_path(), dir + "/dds", fs::copy_options::recursive);
  return dir + "/config";
}

std::string base_config_of(const std::string& agent) {
  return satyrr::testing::read_file(std::string(SATYRR_CONFIG_DIR) + (agent == SATYRR_ROBOT_AGENT ? "/robot.yaml" : "/hmi.yaml"));
}
int lines_of(const std::string& s) { return static_cast<int>(std::count(s.begin(), s.end(), '\n')); }
// ":<line><rest>" built by appending: GCC 12 at -O3 reports a false -Wrestrict on
// `":" + std::to_string(line)` (operator+(const char*, std::string&&), GCC bug 105651).
std::string at_line(int line, const char* rest) {
  std::string s = ":";
  s += std::to_string(line);
  s += rest;
  return s;
}

struct BadConfig {
  const char* name;
  std::string text;       // empty with missing=true: the file does not exist
  std::string expect;     // substring of stderr after the file name, e.g. ":3: loop.rate_hz"
  bool missing = false;
};

std::vector<BadConfig> bad_configs(const std::string& base) {
  return {
      {"unknown_top_level_key", base + "bogus: 1\n", at_line(lines_of(base) + 1, ": bogus: unknown key")},
      {"unknown_nested_key", "loop:\n  rate_hz: 833\n  rate_hzz: 5\n", ":3: loop.rate_hzz: unknown key"},
      {"wrong_type", "loop:\n  rate_hz: fast\n", ":2: loop.rate_hz: must be a number"},
      {"negative_rate", "loop:\n  rate_hz: -5\n", ":2: loop.rate_hz: must be in"},
      {"nan_rate", "loop:\n  rate_hz: .nan\n", ":2: loop.rate_hz: must be a finite number"},
      {"infinite_rate", "loop:\n  rate_hz: .inf\n", ":2: loop.rate_hz: must be a finite number"},
      {"syntax_error", "loop:\n  rate_hz: [833\n", ":3: YAML syntax error"},
      {"empty_file", "", ": file is empty"},
      {"top_level_list", "- 1\n- 2\n", ":1: top level must be a mapping"},
      {"priority_out_of_range", "realtime:\n  sched_fifo_priority: 150\n", ":2: realtime.sched_fifo_priority: must be in [0, 99]"},
      {"dds_priority_not_below_loop", "realtime:\n  sched_fifo_priority: 70\n  dds_sched_fifo_priority: 70\n",
       ":2: realtime.dds_sched_fifo_priority: must be 0 or below sched_fifo_priority (70)"},
      {"section_not_a_mapping", "realtime: 5\n", ":1: realtime: must be a mapping"},
      {"bad_boolean", "realtime:\n  lock_memory: maybe\n", ":2: realtime.lock_memory: must be true or false"},
      {"domain_out_of_range", "dds:\n  domain_id: -1\n", ":2: dds.domain_id: must be in [0, 232]"},
      {"missing_profiles_file", "dds:\n  profiles_file: /nonexistent/profiles.xml\n", ":2: dds.profiles_file: no such file"},
      {"bad_peer_address", "dds:\n  initial_peers: [robot.local]\n",
       ":2: dds.initial_peers: 'robot.local' is not an IPv4 address"},
      {"missing_file", "", ": cannot open", true},
  };
}

TEST(BadConfig, when_config_is_malformed_expect_exit_2_naming_file_line_and_key_and_no_dds_traffic) {
  DiscoveryCounter watcher;
  auto* factory = fdds::DomainParticipantFactory::get_instance();
  auto* participant = factory->create_participant(SATYRR_TEST_DOMAIN_ID, fdds::PARTICIPANT_QOS_DEFAULT, &watcher);
  ASSERT_NE(participant, nullptr);
  const std::string dir = copy_deploy_tree(satyrr::testing::make_temp_dir("badcfg"));
  const std::string domain = std::to_string(SATYRR_TEST_DOMAIN_ID);

  for (const char* agent : {SATYRR_ROBOT_AGENT, SATYRR_HMI_AGENT}) {
    for (const auto& bad : bad_configs(base_config_of(agent))) {
      SCOPED_TRACE(std::string(bad.name) + " / " + agent);
      const std::string path = dir + "/" + bad.name + ".yaml";
      if (!bad.missing) satyrr::testing::write_file(path, bad.text);
      ChildProcess p(agent, {"-c", path, "--domain-id", domain, "--duration", "1", "-q", "--state-dir", dir}, dir + "/" + bad.name);
      const auto rc = p.wait(20);
      ASSERT_TRUE(rc.has_value());
      EXPECT_EQ(*rc, 2) << p.stderr_text();
      EXPECT_NE(p.stderr_text().find(path + bad.expect), std::string::npos)
          << "stderr: " << p.stderr_text() << "expected: " << path + bad.expect;
    }
  }
  std::this_thread::sleep_for(std::chrono::milliseconds(500));
  EXPECT_EQ(watcher.count.load(), 0) << "a rejected agent created a DDS participant";

  // Positive control: the watcher does see an agent that starts.
  ChildProcess good(SATYRR_ROBOT_AGENT, {"-c", dir + "/robot.yaml", "--domain-id", domain, "--duration", "1.5", "-q",
                                         "--state-dir", dir},
                    dir + "/good");
  ASSERT_TRUE(good.wait(20).has_value());
  std::this_thread::sleep_for(std::chrono::milliseconds(300));
  EXPECT_GT(watcher.count.load(), 0) << "the discovery watcher saw nothing: the check above proves nothing";
  participant->delete_contained_entities();
  factory->delete_participant(participant);
}

TEST(AgentCli, help_exits_0_and_bad_option_exits_2) {
  const std::string dir = satyrr::testing::make_temp_dir("cli");
  for (const char* agent : {SATYRR_ROBOT_AGENT, SATYRR_HMI_AGENT}) {
    ChildProcess help(agent, {"--help"}, dir + "/help");
    EXPECT_EQ(help.wait(10), 0);
    EXPECT_NE(help.stdout_text().find("--config"), std::string::npos);
    ChildProcess bad(agent, {"--no-such-option"}, dir + "/bad");
    EXPECT_EQ(bad.wait(10), 2);
  }
}

}  // namespace
