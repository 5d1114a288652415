// Pure parts of the network-fault suite: the delayer's schedule, the rulesets and counter
// parsing, namespace names, the tolerances and the checks (no root, no network).
#include <gtest/gtest.h>

#include "delay_schedule.hpp"
#include "netns_pair.hpp"
#include "nft_rules.hpp"
#include "scenario.hpp"
#include "scenario_checks.hpp"

namespace {

using namespace satyrr::fault;

TEST(DelaySchedule, when_jitter_is_asked_expect_holds_within_bounds_and_arrival_order_kept) {
  DelaySchedule s({20.0, 4.0, 0.0, 0.0, 0.0}, 7);
  std::int64_t last = 0;
  for (int i = 0; i < 5000; ++i) {
    const std::int64_t t = i * 1'000'000LL;
    const auto d = s.on_packet(t);
    EXPECT_GE(d.release_ns, last);
    EXPECT_GE(d.release_ns - t, 16'000'000LL);
    EXPECT_LE(d.release_ns - t, 24'000'000LL + 1'000'000LL)
        << "FIFO clamp adds at most one spacing";
    last = d.release_ns;
  }
}

TEST(DelaySchedule, when_reordering_is_asked_expect_held_back_packets_released_after_later_ones) {
  DelaySchedule s({1.0, 0.0, 10.0, 3.0, 0.0}, 3);
  int held = 0;
  for (int i = 0; i < 2000; ++i) {
    const auto d = s.on_packet(i * 1'000'000LL);
    if (d.held_back) {
      ++held;
      EXPECT_EQ(d.release_ns, i * 1'000'000LL + 4'000'000LL);
    }
  }
  EXPECT_NEAR(held, 200, 60);
}

TEST(DelaySchedule, when_parameters_are_inconsistent_expect_rejection) {
  EXPECT_THROW(validate({1.0, 2.0, 0.0, 0.0, 0.0}), std::invalid_argument);
  EXPECT_THROW(validate({1.0, 0.0, 5.0, 0.0, 0.0}), std::invalid_argument);
  EXPECT_THROW(validate({1.0, 0.0, 0.0, 0.0, 101.0}), std::invalid_argument);
}

TEST(NftRules, when_domain_is_given_expect_rtps_well_known_ports) {
  const DdsPorts p = dds_ports(150);
  EXPECT_EQ(p.robot_meta, 44910);
  EXPECT_EQ(p.robot_user, 44911);
  EXPECT_EQ(p.hmi_meta, 44912);
  EXPECT_EQ(p.hmi_user, 44913);
}

TEST(NftRules, when_loss_is_asked_expect_per_mille_numgen_rule) {
  EXPECT_EQ(loss_rule(1.0), "numgen random mod 1000 < 10 counter name \"rx_user_drop\" drop\n");
  EXPECT_THROW(loss_rule(0.0), std::invalid_argument);
  EXPECT_EQ(add_rules("ingress_user", loss_rule(30.0)),
            "add rule inet satyrr_fault ingress_user numgen random mod 1000 < 300 counter name "
            "\"rx_user_drop\" drop\n");
}

TEST(NftRules, when_counters_are_listed_expect_them_parsed) {
  const std::string text =
      "table inet satyrr_fault {\n\tcounter tx_user {\n\t\tpackets 5971 bytes 1486164\n\t}\n"
      "\tcounter rx_user_drop {\n\t\tpackets 0 bytes 0\n\t}\n}\n";
  const auto c = parse_counters(text);
  ASSERT_EQ(c.size(), 2u);
  EXPECT_EQ(c.at("tx_user").packets, 5971u);
  EXPECT_EQ(c.at("rx_user_drop").bytes, 0u);
}

TEST(NetnsNames, when_names_are_ours_expect_owner_pid_else_nothing) {
  const NetnsNames n = netns_names_for(4194304);
  EXPECT_LE(n.hmi_if.size(), 15u);
  EXPECT_EQ(netns_owner(n.hmi_ns), 4194304);
  EXPECT_EQ(netns_owner(n.robot_ns), 4194304);
  EXPECT_FALSE(netns_owner("satyrr-fault-12-x"));
  EXPECT_FALSE(netns_owner("other"));
  EXPECT_EQ(parse_netns_list("a (id: 0)\nb\n"), (std::vector<std::string>{"a", "b"}));
}

TEST(ScenarioTable, when_listed_expect_every_fault_of_the_issue) {
  const auto& t = scenario_table();
  EXPECT_GE(t.size(), 12u);
  auto has = [&](FaultKind k) {
    for (const auto& s : t)
      if (s.kind == k) return true;
    return false;
  };
  for (FaultKind k : {FaultKind::kLoss, FaultKind::kBlackout, FaultKind::kDelay,
                      FaultKind::kReorder, FaultKind::kDuplicate, FaultKind::kBandwidth}) {
    EXPECT_TRUE(has(k));
  }
  for (const auto& s : t) EXPECT_NO_THROW(validate(s.delay)) << s.name;
}

TEST(ScenarioChecks, when_monitor_loss_is_off_by_more_than_tolerance_expect_failure) {
  EXPECT_DOUBLE_EQ(loss_tolerance_pp(1.0), 0.5);
  EXPECT_DOUBLE_EQ(loss_tolerance_pp(30.0), 4.5);
  Scenario s = scenario_table().at(2);
  ScenarioResult r;
  r.robot_status = r.hmi_status = 0;
  r.command = {};
  r.command.sent = r.command.arrived = 10000;
  r.command.wire_loss_percent = 10.0;
  r.command.loss_percent = 12.0;
  r.state = r.command;
  r.state.loss_percent = 10.4;
  const auto checks = check_scenario(s, r, nullptr);
  bool cmd_failed = false, state_passed = false, safety_na = false;
  for (const auto& c : checks) {
    if (c.name.rfind("command loss", 0) == 0) cmd_failed = !c.passed;
    if (c.name.rfind("state loss", 0) == 0) state_passed = c.passed;
    if (c.not_available) safety_na = !c.passed;
  }
  EXPECT_TRUE(cmd_failed);
  EXPECT_TRUE(state_passed);
  EXPECT_TRUE(safety_na) << "a missing summary key must fail, not pass";
}

// The blackout of a baseline run: the harness asked for it at 3.80 s, the rules were in
// place at 3.90 s, the robot safe-stopped at 3.85 s (commands stopped by ~3.75 + stale 0.1).
ScenarioResult blackout_result(double stop_t_s) {
  ScenarioResult r;
  r.robot_status = r.hmi_status = 0;
  r.fault_on_t_s = 3.80;
  r.fault_on_done_t_s = 3.90;
  r.fault_off_t_s = 5.80;
  r.fault_off_done_t_s = 5.88;
  r.rearm_t_s = 7.80;
  r.hmi_stop_t_s = 11.0;
  r.robot_start_unix_s = 100.0;
  r.robot_summary = YAML::Load(
      "start_realtime_ns: 100000000000\nsafety:\n  state: TELEOPERATED\n  transitions:\n"
      "    - {t_s: 0.5, state: BALANCING}\n    - {t_s: 0.8, state: TELEOPERATED}\n"
      "    - {t_s: " +
      std::to_string(stop_t_s) +
      ", state: SAFE_STOP}\n"
      "    - {t_s: 7.9, state: TELEOPERATED}\n");
  return r;
}

bool check_passed(const std::vector<Check>& checks, const std::string& name) {
  for (const auto& c : checks) {
    if (c.name == name) return c.passed;
  }
  ADD_FAILURE() << "no check named " << name;
  return false;
}

TEST(ScenarioChecks,
     when_safe_stop_falls_between_asking_for_the_blackout_and_its_rules_in_place_expect_pass) {
  const Scenario* blackout = nullptr;
  for (const auto& s : scenario_table()) {
    if (s.kind == FaultKind::kBlackout) blackout = &s;
  }
  ASSERT_NE(blackout, nullptr);
  const std::string name = "safe_stop within 0.5 s of the blackout";
  EXPECT_TRUE(check_passed(check_scenario(*blackout, blackout_result(3.85), nullptr), name));
  EXPECT_TRUE(check_passed(check_scenario(*blackout, blackout_result(4.39), nullptr), name));
  EXPECT_FALSE(check_passed(check_scenario(*blackout, blackout_result(4.41), nullptr), name))
      << "too late";
  EXPECT_FALSE(check_passed(check_scenario(*blackout, blackout_result(3.79), nullptr), name))
      << "a safe stop before the harness asked for the blackout is not its effect";
}

}  // namespace

TEST(ScenarioChecks,
     when_an_agent_loop_woke_50_ms_late_or_more_expect_a_host_stall_named_else_none) {
  ScenarioResult r;
  EXPECT_EQ(host_stall(r), "") << "no summaries: no verdict";
  r.robot_summary = YAML::Load("loop: {lateness_us_max: 9437.4}");
  r.hmi_summary = YAML::Load("loop: {lateness_us_max: 49999.0}");
  EXPECT_EQ(host_stall(r), "");
  r.hmi_summary = YAML::Load("loop: {lateness_us_max: 102039.0}");
  EXPECT_EQ(host_stall(r), "hmi loop woke 102.0 ms late");
  r.robot_summary = YAML::Load("loop: {lateness_us_max: 50000.0}");
  EXPECT_EQ(host_stall(r), "robot loop woke 50.0 ms late, hmi loop woke 102.0 ms late");
}
