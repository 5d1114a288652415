// Benchmark (prints figures, asserts nothing): the cost of in-agent recording (`recording:`).
// Runs robot_agent + hmi_agent (loopback, simulated devices, scripted steady stream) with
// recording off and on (each agent recording what its own DDS edge writes and takes, fed
// from its loop, status and listener threads through RecordTaps, into its own bag), alternating
// `rounds` times in one invocation, and prints per run both agents' loop lateness
// (p50/p99/max, from their summaries), the command latency the robot's link monitor
// measured (HMI send stamp -> robot arrival: p50/p99/p99.9/max) and, with recording on,
// the samples the agents' recorders wrote and dropped.
//   recording_cost_bench [duration_s=10] [rounds=2]
#include <yaml-cpp/yaml.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <string>
#include <vector>

#include "satyrr/testing/process.hpp"

namespace {

using satyrr::testing::ChildProcess;

struct Result {
  double robot_late_p50_us = 0, robot_late_p99_us = 0, robot_late_max_us = 0;
  double hmi_late_p50_us = 0, hmi_late_p99_us = 0, hmi_late_max_us = 0;
  double p50_ms = 0, p99_ms = 0, p999_ms = 0, max_ms = 0;
  std::uint64_t written = 0, dropped = 0;
  bool ok = false;
};

void recorder_counts(const std::string& dir, Result& r) {
  if (!std::filesystem::exists(dir)) return;
  for (const auto& bag : std::filesystem::directory_iterator(dir)) {
    const auto f = bag.path() / "record_summary.yaml";
    if (!std::filesystem::exists(f)) continue;
    for (const auto& t : YAML::LoadFile(f.string())["recording"]["topics"]) {
      r.written += t.second["written"].as<std::uint64_t>();
      r.dropped += t.second["dropped_ring"].as<std::uint64_t>() +
                   t.second["dropped_write"].as<std::uint64_t>();
    }
  }
}

Result run(const std::string& dir, const std::string& tag, bool record, double duration_s,
           int domain) {
  const std::string d = std::to_string(duration_s + 3.0);
  std::vector<std::string> ra = {"-c",
                                 SATYRR_CONFIG_DIR "/robot.yaml",
                                 "--domain-id",
                                 std::to_string(domain),
                                 "--duration",
                                 d,
                                 "-q",
                                 "--summary-file",
                                 dir + "/" + tag + "_r.yaml",
                                 "--state-dir",
                                 dir};
  std::vector<std::string> ha = {"-c",
                                 SATYRR_CONFIG_DIR "/hmi.yaml",
                                 "--domain-id",
                                 std::to_string(domain),
                                 "--duration",
                                 d,
                                 "-q",
                                 "--summary-file",
                                 dir + "/" + tag + "_h.yaml",
                                 "--set",
                                 "input=scripted",
                                 "--set",
                                 "goal.enabled=false"};
  const std::string bags = dir + "/" + tag + "_bags";
  if (record) {
    for (auto* a : {&ra, &ha}) {
      a->insert(a->end(), {"--set", "recording.enabled=true", "--set", "recording.dir=" + bags});
    }
  }
  ChildProcess robot(SATYRR_ROBOT_AGENT, ra, dir + "/" + tag + "_robot");
  ChildProcess hmi(SATYRR_HMI_AGENT, ha, dir + "/" + tag + "_hmi");
  Result res;
  const auto rr = robot.wait(duration_s + 40), hr = hmi.wait(duration_s + 40);
  if (!rr || !hr || *rr != 0 || *hr != 0) {
    std::fprintf(stderr, "%s: an agent failed: %s %s\n", tag.c_str(), robot.stderr_text().c_str(),
                 hmi.stderr_text().c_str());
    return res;
  }
  const YAML::Node r = YAML::LoadFile(dir + "/" + tag + "_r.yaml")["robot_agent"];
  const YAML::Node h = YAML::LoadFile(dir + "/" + tag + "_h.yaml")["hmi_agent"];
  res.robot_late_p50_us = r["loop"]["lateness_us_p50"].as<double>();
  res.robot_late_p99_us = r["loop"]["lateness_us_p99"].as<double>();
  res.robot_late_max_us = r["loop"]["lateness_us_max"].as<double>();
  res.hmi_late_p50_us = h["loop"]["lateness_us_p50"].as<double>();
  res.hmi_late_p99_us = h["loop"]["lateness_us_p99"].as<double>();
  res.hmi_late_max_us = h["loop"]["lateness_us_max"].as<double>();
  const YAML::Node ow = r["link"]["one_way_total"];
  res.p50_ms = ow["p50_ms"].as<double>();
  res.p99_ms = ow["p99_ms"].as<double>();
  res.p999_ms = ow["p999_ms"].as<double>();
  res.max_ms = ow["max_ms"].as<double>();
  recorder_counts(bags, res);
  res.ok = true;
  return res;
}

void print(const std::string& name, const Result& r) {
  std::printf(
      "%-22s %7.1f %7.1f %8.1f | %7.1f %7.1f %8.1f | %7.3f %7.3f %8.3f %7.3f | %9llu %7llu\n",
      name.c_str(), r.robot_late_p50_us, r.robot_late_p99_us, r.robot_late_max_us,
      r.hmi_late_p50_us, r.hmi_late_p99_us, r.hmi_late_max_us, r.p50_ms, r.p99_ms, r.p999_ms,
      r.max_ms, static_cast<unsigned long long>(r.written),
      static_cast<unsigned long long>(r.dropped));
}

}  // namespace

int main(int argc, char** argv) {
  const double duration_s = argc > 1 ? std::atof(argv[1]) : 10.0;
  const int rounds = argc > 2 ? std::atoi(argv[2]) : 2;
  const std::string dir = satyrr::testing::make_temp_dir("bench-recording");
  std::printf(
      "in-agent recording off vs on, %.0f s per run, %d rounds alternating, loopback, simulated "
      "devices\n",
      duration_s, rounds);
  std::printf("%-22s %-26s | %-26s | %-32s | %s\n", "", "robot loop lateness [us]",
              "hmi loop lateness [us]", "command one-way [ms]", "recorded");
  std::printf("%-22s %7s %7s %8s | %7s %7s %8s | %7s %7s %8s %7s | %9s %7s\n", "", "p50", "p99",
              "max", "p50", "p99", "max", "p50", "p99", "p99.9", "max", "written", "dropped");
  for (int i = 0; i < rounds; ++i) {
    const Result off = run(dir, "off" + std::to_string(i), false, duration_s, 183);
    const Result on = run(dir, "on" + std::to_string(i), true, duration_s, 184);
    if (!off.ok || !on.ok) return 1;
    print("recording off, round " + std::to_string(i + 1), off);
    print("recording on,  round " + std::to_string(i + 1), on);
  }
  std::printf("bags and summaries in %s\n", dir.c_str());
  return 0;
}
