// Network-fault suite (issue 8): every scenario of scenario_table.cpp runs both agents in
// their own network namespaces over a veth pair with the fault injected on the real packets;
// the report of the whole run is printed at the end. Needs root (skips otherwise, saying so).
#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <iostream>
#include <memory>

#include "report.hpp"
#include "scenario_checks.hpp"
#include "scenario_run.hpp"

namespace {

using namespace satyrr::fault;

std::unique_ptr<NetnsPair> g_pair;
std::vector<ReportRow> g_rows;
std::string g_mechanism;
bool g_netem = false;
std::string g_setup_error;

class FaultSuiteEnvironment : public ::testing::Environment {
 public:
  void SetUp() override {
    if (geteuid() != 0) return;
    try {
      g_pair = std::make_unique<NetnsPair>();
      g_netem = netem_available(*g_pair);
    } catch (const std::exception& e) {
      g_setup_error = e.what();
      return;
    }
    g_mechanism =
        g_netem ? "mechanism: netem (sch_netem present) for loss/delay/reorder/duplication; nft "
                  "drop-all "
                  "for blackout; tbf for the bandwidth cap"
                : "mechanism: fallback (no sch_netem on this kernel): nftables numgen drops at the "
                  "receiver's ingress, NFQUEUE fault_delayer (via iptables-nft) at the sender's "
                  "egress, "
                  "nft drop-all for the blackout, tbf for the bandwidth cap";
  }
  void TearDown() override {
    if (!g_rows.empty()) std::cout << format_report(g_rows, g_mechanism) << std::flush;
    g_pair.reset();
  }
};

const auto* const kEnv = ::testing::AddGlobalTestEnvironment(new FaultSuiteEnvironment);

class FaultScenario : public ::testing::TestWithParam<std::size_t> {};

TEST_P(FaultScenario, expected_outcome_and_measurements_agree_with_the_wire) {
  if (geteuid() != 0)
    GTEST_SKIP() << "the network-fault suite needs root (network namespaces, nftables, tc)";
  ASSERT_TRUE(g_setup_error.empty()) << g_setup_error;
  const Scenario& s = scenario_table().at(GetParam());
  RunEnv env{SATYRR_ROBOT_AGENT,      SATYRR_HMI_AGENT,     SATYRR_FAULT_DELAYER,
             SATYRR_FAULT_CONFIG_DIR, SATYRR_PROFILES_FILE, g_netem};
  const ScenarioResult* baseline = nullptr;
  for (const auto& row : g_rows) {
    if (row.scenario.kind == FaultKind::kNone) baseline = &row.result;
  }
  // One domain per attempt (ports 7400 + 250 d stay below 65536 for d <= 232). A failed run
  // during which an agent's real-time loop was held off by the host (host_stall) is run
  // once more, said in the report; a run that fails without such a stall is never repeated.
  ScenarioResult r;
  std::vector<Check> checks;
  std::vector<std::string> stalled_attempts;
  for (int attempt = 0; attempt < 2; ++attempt) {
    const int domain = 200 + static_cast<int>(GetParam()) + 16 * attempt;
    r = run_scenario(s, domain, env, *g_pair);
    checks = check_scenario(s, r, baseline);
    const bool failed =
        std::any_of(checks.begin(), checks.end(), [](const Check& c) { return !c.passed; });
    const std::string stall = host_stall(r);
    if (!failed || stall.empty() || attempt == 1) break;
    stalled_attempts.push_back(stall);
    std::cout << s.name << ": attempt " << attempt + 1 << " failed during a host stall (" << stall
              << "): running it once more\n"
              << std::flush;
  }
  if (!stalled_attempts.empty()) {
    checks.insert(checks.begin(), Check{"earlier attempt ended in a host stall (not counted)", true,
                                        false, stalled_attempts.front()});
  }
  for (const auto& c : checks) {
    EXPECT_TRUE(c.passed) << s.name << ": " << c.name << ": " << c.detail;
  }
  if (r.robot_status != 0) std::cout << "robot stderr:\n" << r.robot_stderr << "\n";
  if (r.hmi_status != 0) std::cout << "hmi stderr:\n" << r.hmi_stderr << "\n";
  g_rows.push_back({s, std::move(r), std::move(checks)});
}

std::string scenario_name(const ::testing::TestParamInfo<std::size_t>& info) {
  return scenario_table().at(info.param).name;
}

INSTANTIATE_TEST_SUITE_P(Table, FaultScenario,
                         ::testing::Range<std::size_t>(0, scenario_table().size()), scenario_name);

}  // namespace
