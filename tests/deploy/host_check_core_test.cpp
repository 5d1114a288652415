// Host check judgements: kernel facts, probes, jitter and clock status in, PASS/WARN/FAIL out.
#include <gtest/gtest.h>

#include "satyrr/host_check/checks.hpp"

namespace {
using namespace satyrr::host_check;

constexpr const char* kChronySynced = R"(Reference ID    : C0A80001 (192.168.0.1)
Stratum         : 3
Ref time (UTC)  : Thu Jan 01 00:00:00 2024
System time     : 0.000012345 seconds slow of NTP time
Last offset     : -0.000001234 seconds
RMS offset      : 0.000004321 seconds
Frequency       : 1.234 ppm fast
Leap status     : Normal
)";

constexpr const char* kChronyUnsynced = R"(Reference ID    : 00000000 ()
Stratum         : 0
System time     : 0.000000000 seconds fast of NTP time
Leap status     : Not synchronised
)";

constexpr const char* kPmcSlave = R"(sending: GET TIME_STATUS_NP
	90e2ba.fffe.0d3e18-1 seq 0 RESPONSE MANAGEMENT TIME_STATUS_NP
		master_offset              -2500
		ingress_time               1420565612346456321
		gmPresent                  true
		gmIdentity                 001b21.fffe.6fa06d
)";

constexpr const char* kPmcGrandmaster = R"(sending: GET TIME_STATUS_NP
	001b21.fffe.6fa06d-1 seq 0 RESPONSE MANAGEMENT TIME_STATUS_NP
		master_offset              0
		gmPresent                  false
		gmIdentity                 001b21.fffe.6fa06d
)";

TEST(HostCheckKernel, preemption_model_comes_from_realtime_flag_then_uname) {
  EXPECT_EQ(preempt_model({"1\n", "#1 SMP PREEMPT_DYNAMIC", std::nullopt}), PreemptModel::kRt);
  EXPECT_EQ(preempt_model({std::nullopt, "#1 SMP PREEMPT_RT Debian 6.1.0-rt", std::nullopt}),
            PreemptModel::kRt);
  EXPECT_EQ(preempt_model({std::nullopt, "#1 SMP PREEMPT_DYNAMIC", "none voluntary (full)\n"}),
            PreemptModel::kFull);
  EXPECT_EQ(preempt_model({std::nullopt, "#1 SMP PREEMPT_DYNAMIC", "none (voluntary) full"}),
            PreemptModel::kVoluntary);
  EXPECT_EQ(preempt_model({std::nullopt, "#1 SMP PREEMPT_DYNAMIC", std::nullopt}),
            PreemptModel::kDynamicUnknown);
  EXPECT_EQ(preempt_model({std::nullopt, "#1 SMP Debian 6.1.0", std::nullopt}),
            PreemptModel::kVoluntary);
  EXPECT_EQ(preempt_model({std::nullopt, std::nullopt, std::nullopt}), PreemptModel::kUnknown);
}

TEST(HostCheckKernel, when_kernel_not_rt_expect_warn_or_fail_when_rt_required) {
  Thresholds t;
  const KernelFacts dyn{std::nullopt, "#1 SMP PREEMPT_DYNAMIC", std::nullopt};
  EXPECT_EQ(check_preemption(dyn, t).level, Level::kWarn);
  t.require_preempt_rt = true;
  EXPECT_EQ(check_preemption(dyn, t).level, Level::kFail);
  EXPECT_EQ(check_preemption({"1", "#1 SMP PREEMPT_RT", std::nullopt}, t).level, Level::kPass);
  EXPECT_EQ(check_preemption({std::nullopt, "#1 SMP", std::nullopt}, Thresholds{}).level,
            Level::kFail)
      << "a kernel without preemption is never ready";
}

TEST(HostCheckKernel, rt_throttling_isolated_cpus_and_governors) {
  EXPECT_EQ(check_rt_throttling("-1\n", "1000000\n").level, Level::kPass);
  EXPECT_EQ(check_rt_throttling("950000\n", "1000000\n").level, Level::kWarn);
  Thresholds t;
  EXPECT_EQ(check_isolated_cpus("2-3\n", "2-3\n", t).level, Level::kPass);
  EXPECT_EQ(check_isolated_cpus("\n", std::nullopt, t).level, Level::kWarn);
  t.require_isolated_cpus = true;
  EXPECT_EQ(check_isolated_cpus("\n", std::nullopt, t).level, Level::kFail);
  EXPECT_EQ(check_governors({}).level, Level::kPass);
  EXPECT_EQ(check_governors({{"cpu0", "performance"}, {"cpu1", "performance\n"}}).level,
            Level::kPass);
  const auto r = check_governors({{"cpu0", "performance"}, {"cpu1", "powersave"}});
  EXPECT_EQ(r.level, Level::kWarn);
  EXPECT_NE(r.detail.find("cpu1:powersave"), std::string::npos) << r.detail;
}

TEST(HostCheckProbes, when_sched_fifo_or_mlockall_refused_expect_fail) {
  EXPECT_EQ(check_sched_fifo(Probe{0, "RLIMIT_RTPRIO 99/99"}, 80).level, Level::kPass);
  EXPECT_EQ(check_sched_fifo(Probe{EPERM, "RLIMIT_RTPRIO 0/0"}, 80).level, Level::kFail);
  EXPECT_EQ(check_sched_fifo(std::nullopt, 80).level, Level::kSkip);
  EXPECT_EQ(check_mlockall(Probe{0, ""}).level, Level::kPass);
  EXPECT_EQ(check_mlockall(Probe{ENOMEM, "RLIMIT_MEMLOCK 8388608/8388608"}).level, Level::kFail);
}

TEST(HostCheckJitter, percentiles_are_nearest_rank_in_microseconds) {
  std::vector<std::int64_t> ns;
  for (int i = 100; i >= 1; --i) ns.push_back(i * 1000);  // 1..100 us, unsorted
  const auto s = jitter_stats(ns);
  EXPECT_EQ(s.samples, 100U);
  EXPECT_DOUBLE_EQ(s.p50_us, 50.0);
  EXPECT_DOUBLE_EQ(s.p99_us, 99.0);
  EXPECT_DOUBLE_EQ(s.max_us, 100.0);
  std::vector<std::int64_t> none;
  EXPECT_EQ(jitter_stats(none).samples, 0U);
}

TEST(HostCheckJitter, levels_follow_the_thresholds) {
  Thresholds t;
  JitterStats s{2000, 10.0, 50.0, 200.0, 1000.0, 2.0, true};
  EXPECT_EQ(check_jitter(s, "", t).level, Level::kPass);
  s.max_us = 400.0;
  EXPECT_EQ(check_jitter(s, "", t).level, Level::kWarn) << "max above 300 us";
  s.p99_us = 600.0;
  EXPECT_EQ(check_jitter(s, "", t).level, Level::kFail) << "p99 above 500 us";
  t.jitter_p99_fail_us = 700.0;
  t.jitter_p99_warn_us = 700.0;
  t.jitter_max_warn_us = 1000.0;
  EXPECT_EQ(check_jitter(s, "", t).level, Level::kPass) << "thresholds are configurable";
  EXPECT_EQ(check_jitter(std::nullopt, "", t).level, Level::kSkip);
}

TEST(HostCheckClock, chrony_tracking_is_parsed_with_sign) {
  const auto c = parse_chrony_tracking(kChronySynced);
  ASSERT_TRUE(c.has_value());
  EXPECT_TRUE(c->synchronised);
  EXPECT_NEAR(c->offset_us, -12.345, 1e-6) << "slow of NTP time is a negative offset";
  const auto u = parse_chrony_tracking(kChronyUnsynced);
  ASSERT_TRUE(u.has_value());
  EXPECT_FALSE(u->synchronised);
  EXPECT_FALSE(parse_chrony_tracking("506 Cannot talk to daemon\n").has_value());
}

TEST(HostCheckClock, pmc_time_status_is_parsed_and_grandmaster_counts_as_synced) {
  const auto s = parse_pmc_time_status(kPmcSlave);
  ASSERT_TRUE(s.has_value());
  EXPECT_TRUE(s->synchronised);
  EXPECT_DOUBLE_EQ(s->offset_us, -2.5);
  const auto gm = parse_pmc_time_status(kPmcGrandmaster);
  ASSERT_TRUE(gm.has_value());
  EXPECT_TRUE(gm->synchronised) << gm->detail;
  EXPECT_FALSE(parse_pmc_time_status("sending: GET TIME_STATUS_NP\n").has_value());
}

TEST(HostCheckClock, levels_follow_sync_state_and_offset) {
  Thresholds t;
  EXPECT_EQ(check_clock_sync(parse_chrony_tracking(kChronySynced), "chronyc", t).level,
            Level::kPass);
  EXPECT_EQ(check_clock_sync(parse_chrony_tracking(kChronyUnsynced), "chronyc", t).level,
            Level::kFail);
  EXPECT_EQ(check_clock_sync(std::nullopt, "chronyc, pmc", t).level, Level::kFail);
  ClockSync far{"chrony", true, 250.0, ""};
  EXPECT_EQ(check_clock_sync(far, "", t).level, Level::kWarn);
  far.offset_us = -2000.0;
  EXPECT_EQ(check_clock_sync(far, "", t).level, Level::kFail);
  t.require_clock_sync = false;
  EXPECT_EQ(check_clock_sync(std::nullopt, "chronyc, pmc", t).level, Level::kWarn);
}

TEST(HostCheckReport, ready_means_no_fail_and_report_has_a_result_line) {
  std::vector<CheckResult> r{
      {"a", Level::kPass, "x"}, {"b", Level::kWarn, "y"}, {"c", Level::kSkip, "z"}};
  EXPECT_TRUE(host_ready(r));
  EXPECT_NE(format_report(r).find("RESULT: READY (0 FAIL, 1 WARN)"), std::string::npos)
      << format_report(r);
  r.push_back({"d", Level::kFail, "w"});
  EXPECT_FALSE(host_ready(r));
  EXPECT_NE(format_report(r).find("FAIL  d"), std::string::npos) << format_report(r);
  EXPECT_NE(format_report(r).find("RESULT: NOT READY (1 FAIL, 1 WARN)"), std::string::npos);
}

}  // namespace
