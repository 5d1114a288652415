// An exception that escapes an agent's set-up — here std::bad_alloc, the one most likely to
// be met for real — must end the process with exit status 1 and a message, never with
// std::terminate's abort (exit 134 and nothing on stderr).
//
// The agent runs under an address-space limit (RLIMIT_AS, `ulimit -v` in a shell that then
// execs it) with a config that is valid YAML, under the 1 MiB file limit, but whose parse
// needs far more memory than a small config: half a million list elements under an unknown
// key. Without the limit that config is an ordinary config error (exit 2, "unknown key"),
// which proves the file reaches the parser and that only the memory makes the difference.
// The limit is calibrated per agent: the smallest one (to 8 MiB) under which a small
// config still runs to its config error, plus a margin far below what the big parse needs.
#include <gtest/gtest.h>

#include <filesystem>
#include <string>
#include <vector>

#include "satyrr/testing/process.hpp"

namespace {

using satyrr::testing::ChildProcess;

std::string base_config_of(const std::string& agent) {
  return satyrr::testing::read_file(std::string(SATYRR_CONFIG_DIR) +
                                    (agent == SATYRR_ROBOT_AGENT ? "/robot.yaml" : "/hmi.yaml"));
}

struct AgentRun {
  int rc = -1;
  std::string err;
};

// The agent under `limit_kib` of address space (0: no limit).
AgentRun run_agent(const std::string& agent, const std::string& config, long limit_kib,
                   const std::string& log) {
  std::vector<std::string> args{"-c",
                                "ulimit -v \"$1\" && shift && exec \"$@\"",
                                "sh",
                                limit_kib > 0 ? std::to_string(limit_kib) : "unlimited",
                                agent,
                                "-c",
                                config,
                                "--domain-id",
                                std::to_string(SATYRR_TEST_DOMAIN_ID),
                                "--duration",
                                "1",
                                "-q"};
  ChildProcess p("/bin/sh", args, log);
  const auto rc = p.wait(60);
  return {rc.value_or(-1), p.stderr_text()};
}

}  // namespace

TEST(SetupFailure, when_set_up_runs_out_of_memory_expect_exit_1_with_a_message_never_an_abort) {
  namespace fs = std::filesystem;
  const std::string dir = satyrr::testing::make_temp_dir("oom");
  fs::copy(SATYRR_CONFIG_DIR, dir + "/config", fs::copy_options::recursive);
  fs::copy(fs::path(SATYRR_PROFILES_FILE).parent_path(), dir + "/dds", fs::copy_options::recursive);

  for (const char* agent : {SATYRR_ROBOT_AGENT, SATYRR_HMI_AGENT}) {
    SCOPED_TRACE(agent);
    const std::string base = base_config_of(agent);
    const std::string small = dir + "/config/small.yaml";
    satyrr::testing::write_file(small, base + "bogus: 1\n");
    std::string big_text = base + "bogus: [0";
    while (big_text.size() < 1'040'000) big_text += ",0";
    big_text += "]\n";
    const std::string big = dir + "/config/big.yaml";
    satyrr::testing::write_file(big, big_text);
    ASSERT_LT(big_text.size(), 1U << 20) << "the big config must be under the file limit";

    // Controls without a limit: both are config errors, found after the whole file was parsed.
    const AgentRun small_free = run_agent(agent, small, 0, dir + "/small_free");
    ASSERT_EQ(small_free.rc, 2) << small_free.err;
    const AgentRun big_free = run_agent(agent, big, 0, dir + "/big_free");
    ASSERT_EQ(big_free.rc, 2) << big_free.err;
    EXPECT_NE(big_free.err.find("bogus: unknown key"), std::string::npos) << big_free.err;

    // Calibrate: the smallest limit (to 8 MiB) under which the small config still gets to
    // its config error.
    long lo = 8 * 1024, hi = 8L * 1024 * 1024;  // KiB: fails at 8 MiB, runs at 8 GiB
    ASSERT_EQ(run_agent(agent, small, hi, dir + "/cal").rc, 2);
    while (hi - lo > 8 * 1024) {
      const long mid = (lo + hi) / 2;
      (run_agent(agent, small, mid, dir + "/cal").rc == 2 ? hi : lo) = mid;
    }
    const long limit = hi + 32 * 1024;  // 32 MiB above what the small config needs
    SCOPED_TRACE("limit " + std::to_string(limit / 1024) + " MiB");
    ASSERT_EQ(run_agent(agent, small, limit, dir + "/small_limited").rc, 2)
        << "the limit allows set-up itself";

    const AgentRun oom = run_agent(agent, big, limit, dir + "/big_limited");
    EXPECT_EQ(oom.rc, 1) << "exit status 134 is std::terminate's abort; stderr: " << oom.err;
    EXPECT_NE(oom.err.find("out of memory during set-up (std::bad_alloc)"), std::string::npos)
        << oom.err;
  }
}
