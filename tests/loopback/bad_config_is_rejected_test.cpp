// Malformed configs: each must stop the agent with exit status 2 and a message naming the
// file, the line and the key, before any DDS entity exists (checked by a DDS participant
// that watches the domain for the agent's participant).
#include <gtest/gtest.h>
#include <sys/stat.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <fastdds/dds/domain/DomainParticipant.hpp>
#include <fastdds/dds/domain/DomainParticipantFactory.hpp>
#include <fastdds/dds/domain/DomainParticipantListener.hpp>
#include <filesystem>
#include <thread>

#include "satyrr/testing/process.hpp"

namespace {

namespace fdds = eprosima::fastdds::dds;
using satyrr::testing::ChildProcess;

class DiscoveryCounter : public fdds::DomainParticipantListener {
 public:
  void on_participant_discovery(
      fdds::DomainParticipant*,
      eprosima::fastrtps::rtps::ParticipantDiscoveryInfo&& info) override {
    if (info.status == eprosima::fastrtps::rtps::ParticipantDiscoveryInfo::DISCOVERED_PARTICIPANT)
      ++count;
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
  return satyrr::testing::read_file(std::string(SATYRR_CONFIG_DIR) +
                                    (agent == SATYRR_ROBOT_AGENT ? "/robot.yaml" : "/hmi.yaml"));
}
int lines_of(const std::string& s) {
  return static_cast<int>(std::count(s.begin(), s.end(), '\n'));
}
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
  std::string text;    // empty with missing=true: the file does not exist
  std::string expect;  // substring of stderr after the file name, e.g. ":3: loop.rate_hz"
  bool missing = false;
  std::string path = "";  // given: use this path (not a file written from `text`)
  // given: `text` goes to <name>.yaml, which the config refers to with `secondary_key`
  // (the error is expected in the secondary file: path + expect uses its path).
  std::string secondary_key = "";
  std::string secondary_text = "";
};

// 1-based line of `key:` at the start of a line of `text` (0: none).
int line_of_top_level_key(const std::string& text, const std::string& key) {
  const std::string probe = "\n" + text;
  const auto at = probe.find("\n" + key + ":");
  return at == std::string::npos ? 0 : lines_of(probe.substr(0, at + 1));
}

// A file of just over 1 MiB that is otherwise the agent's own valid config.
std::string over_1_mib(const std::string& base) {
  return base + "# " + std::string((1U << 20) - base.size(), 'x') + "\n";
}

std::vector<BadConfig> bad_configs(const std::string& base) {
  return {
      {"unknown_top_level_key", base + "bogus: 1\n",
       at_line(lines_of(base) + 1, ": bogus: unknown key")},
      {"unknown_nested_key", "loop:\n  rate_hz: 833\n  rate_hzz: 5\n",
       ":3: loop.rate_hzz: unknown key"},
      {"wrong_type", "loop:\n  rate_hz: fast\n", ":2: loop.rate_hz: must be a number"},
      {"negative_rate", "loop:\n  rate_hz: -5\n", ":2: loop.rate_hz: must be in"},
      {"nan_rate", "loop:\n  rate_hz: .nan\n", ":2: loop.rate_hz: must be a finite number"},
      {"infinite_rate", "loop:\n  rate_hz: .inf\n", ":2: loop.rate_hz: must be a finite number"},
      {"syntax_error", "loop:\n  rate_hz: [833\n", ":3: YAML syntax error"},
      {"empty_file", "", ": file is empty"},
      {"top_level_list", "- 1\n- 2\n", ":1: top level must be a mapping"},
      {"priority_out_of_range", "realtime:\n  sched_fifo_priority: 150\n",
       ":2: realtime.sched_fifo_priority: must be in [0, 99]"},
      {"dds_priority_not_below_loop",
       "realtime:\n  sched_fifo_priority: 70\n  dds_sched_fifo_priority: 70\n",
       ":2: realtime.dds_sched_fifo_priority: must be 0 or below sched_fifo_priority (70)"},
      {"section_not_a_mapping", "realtime: 5\n", ":1: realtime: must be a mapping"},
      {"bad_boolean", "realtime:\n  lock_memory: maybe\n",
       ":2: realtime.lock_memory: must be true or false"},
      {"domain_out_of_range", "dds:\n  domain_id: -1\n", ":2: dds.domain_id: must be in [0, 232]"},
      {"missing_profiles_file", "dds:\n  profiles_file: /nonexistent/profiles.xml\n",
       ":2: dds.profiles_file: no such file"},
      {"bad_peer_address", "dds:\n  initial_peers: [robot.local]\n",
       ":2: dds.initial_peers: 'robot.local' is not an IPv4 address"},
      {"missing_file", "", ": cannot open", true},
      // Hostile input (issue 15).
      {"duplicate_key", "loop:\n  rate_hz: 833\n  rate_hz: 500\n",
       ":3: loop.rate_hz: duplicate key (first given at line 2)"},
      {"duplicate_section", base + "loop:\n  rate_hz: 833\n",
       ":" + std::to_string(lines_of(base) + 1) + ": loop: duplicate key (first given at line " +
           std::to_string(line_of_top_level_key(base, "loop")) + ")"},
      {"empty_value", "loop:\n  rate_hz:\n", ":2: loop.rate_hz: empty value"},
      {"octal_integer", "dds:\n  domain_id: 010\n",
       ":2: dds.domain_id: leading zeros are not allowed"},
      {"over_1_mib", over_1_mib(base),
       ": file is " + std::to_string(over_1_mib(base).size()) +
           " bytes, over the limit of 1048576 bytes (1 MiB)"},
      {"dev_zero", "", ": is a character device, not a regular file; refused", false, "/dev/zero"},
  };
}

// Secondary files read through the same reader: the robot's model file, the HMI's pilot file.
BadConfig secondary_duplicate(const std::string& agent) {
  const bool robot = agent == SATYRR_ROBOT_AGENT;
  const std::string file = robot ? "robot_model.yaml" : "pilots/pilot_b.yaml";
  const std::string text = satyrr::testing::read_file(std::string(SATYRR_CONFIG_DIR) + "/" + file);
  const std::string repeated = robot ? "sim" : "spring";
  const int first = line_of_top_level_key(text, repeated);
  return {"secondary_duplicate",
          "",
          ":" + std::to_string(lines_of(text) + 1) + ": " + repeated +
              ": duplicate key (first given at line " + std::to_string(first) + ")",
          false,
          "",
          robot ? "model_file" : "pilot_file",
          text + repeated + ":\n  x: 1\n"};
}

TEST(BadConfig,
     when_config_is_malformed_expect_exit_2_naming_file_line_and_key_and_no_dds_traffic) {
  DiscoveryCounter watcher;
  auto* factory = fdds::DomainParticipantFactory::get_instance();
  auto* participant =
      factory->create_participant(SATYRR_TEST_DOMAIN_ID, fdds::PARTICIPANT_QOS_DEFAULT, &watcher);
  ASSERT_NE(participant, nullptr);
  const std::string dir = copy_deploy_tree(satyrr::testing::make_temp_dir("badcfg"));
  const std::string domain = std::to_string(SATYRR_TEST_DOMAIN_ID);

  // Paths that are not regular files: refused before reading (a FIFO without a writer
  // would block a reader, /dev/zero never ends).
  const std::string fifo = dir + "/a_fifo.yaml";
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  std::filesystem::create_directory(dir + "/a_directory.yaml");

  for (const char* agent : {SATYRR_ROBOT_AGENT, SATYRR_HMI_AGENT}) {
    auto cases = bad_configs(base_config_of(agent));
    cases.push_back({"fifo", "", ": is a FIFO, not a regular file; refused", false, fifo});
    cases.push_back({"directory", "", ": is a directory, not a regular file; refused", false,
                     dir + "/a_directory.yaml"});
    cases.push_back(secondary_duplicate(agent));
    for (const auto& bad : cases) {
      SCOPED_TRACE(std::string(bad.name) + " / " + agent);
      std::string path = bad.path.empty() ? dir + "/" + bad.name + ".yaml" : bad.path;
      std::string error_path = path;
      if (!bad.secondary_key.empty()) {
        error_path = dir + "/" + bad.name + "_secondary.yaml";
        satyrr::testing::write_file(error_path, bad.secondary_text);
        // The agent's own config with the secondary file's key pointing at the bad copy.
        std::string text = base_config_of(agent);
        const auto at = text.find("\n" + bad.secondary_key + ":");
        ASSERT_NE(at, std::string::npos) << bad.secondary_key;
        const auto end = text.find('\n', at + 1);
        text.replace(at + 1, end - at - 1, bad.secondary_key + ": " + bad.name + "_secondary.yaml");
        satyrr::testing::write_file(path, text);
      } else if (!bad.missing && bad.path.empty()) {
        satyrr::testing::write_file(path, bad.text);
      }
      ChildProcess p(
          agent, {"-c", path, "--domain-id", domain, "--duration", "1", "-q", "--state-dir", dir},
          dir + "/" + bad.name);
      const auto rc = p.wait(20);
      ASSERT_TRUE(rc.has_value());
      EXPECT_EQ(*rc, 2) << p.stderr_text();
      EXPECT_NE(p.stderr_text().find(error_path + bad.expect), std::string::npos)
          << "stderr: " << p.stderr_text() << "expected: " << error_path + bad.expect;
    }
  }
  std::this_thread::sleep_for(std::chrono::milliseconds(500));
  EXPECT_EQ(watcher.count.load(), 0) << "a rejected agent created a DDS participant";

  // Positive control: the watcher does see an agent that starts.
  ChildProcess good(SATYRR_ROBOT_AGENT,
                    {"-c", dir + "/robot.yaml", "--domain-id", domain, "--duration", "1.5", "-q",
                     "--state-dir", dir},
                    dir + "/good");
  ASSERT_TRUE(good.wait(20).has_value());
  std::this_thread::sleep_for(std::chrono::milliseconds(300));
  EXPECT_GT(watcher.count.load(), 0)
      << "the discovery watcher saw nothing: the check above proves nothing";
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
