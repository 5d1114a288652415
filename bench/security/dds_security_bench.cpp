// Benchmark (prints figures, asserts nothing): the cost of DDS Security on the command path.
// Runs robot_agent + hmi_agent (loopback, simulated devices) twice in one invocation, without
// and with DDS Security (certificates made by satyrr-pki in a temp folder; the governance
// encrypts TeleopCommand), alternating `rounds` times, and prints per configuration the
// command latency the robot's link monitor measured (HMI send stamp -> robot arrival, one
// clock: p50/p99/p99.9/max) and each agent's CPU use (utime+stime over the steady part).
//   dds_security_bench [duration_s=10] [rounds=2]
#include <unistd.h>
#include <yaml-cpp/yaml.h>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "satyrr/testing/process.hpp"

namespace {

using satyrr::testing::ChildProcess;

double cpu_s(pid_t pid) {
  std::ifstream f("/proc/" + std::to_string(pid) + "/stat");
  std::string s((std::istreambuf_iterator<char>(f)), std::istreambuf_iterator<char>());
  const auto close = s.rfind(')');
  if (close == std::string::npos) return 0.0;
  std::istringstream in(s.substr(close + 2));
  std::string field;
  unsigned long long utime = 0, stime = 0;
  for (int i = 3; i <= 15; ++i) {
    in >> field;
    if (i == 14) utime = std::stoull(field);
    if (i == 15) stime = std::stoull(field);
  }
  return static_cast<double>(utime + stime) / static_cast<double>(sysconf(_SC_CLK_TCK));
}

bool pki(const std::string& dir, const std::vector<std::string>& args) {
  std::vector<std::string> a = {SATYRR_PKI, "-d", dir + "/lab"};
  a.insert(a.end(), args.begin(), args.end());
  ChildProcess p("/bin/bash", a, dir + "/pki");
  const auto rc = p.wait(60);
  if (!rc || *rc != 0) std::fprintf(stderr, "satyrr-pki failed: %s\n", p.stderr_text().c_str());
  return rc && *rc == 0;
}

struct Result {
  double p50_ms = 0, p99_ms = 0, p999_ms = 0, max_ms = 0;
  std::uint64_t count = 0;
  double robot_cpu_pct = 0, hmi_cpu_pct = 0;
  bool ok = false;
};

Result run(const std::string& dir, const std::string& tag, bool secure, double duration_s,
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
  std::vector<std::string> ha = {"-c", SATYRR_CONFIG_DIR "/hmi.yaml", "--domain-id",
                                 std::to_string(domain), "--duration", d, "-q", "--summary-file",
                                 dir + "/" + tag + "_h.yaml",
                                 // a steady stream, no drive to a mark that ends the motion
                                 "--set", "input=scripted", "--set", "goal.enabled=false"};
  if (secure) {
    for (auto* a : {&ra, &ha}) a->insert(a->end(), {"--set", "security.enabled=true"});
    ra.insert(ra.end(), {"--set", "security.dir=" + dir + "/robot"});
    ha.insert(ha.end(), {"--set", "security.dir=" + dir + "/hmi"});
  }
  ChildProcess robot(SATYRR_ROBOT_AGENT, ra, dir + "/" + tag + "_robot");
  ChildProcess hmi(SATYRR_HMI_AGENT, ha, dir + "/" + tag + "_hmi");
  std::this_thread::sleep_for(std::chrono::seconds(2));  // set-up and discovery (handshakes)
  const double r0 = cpu_s(robot.pid()), h0 = cpu_s(hmi.pid());
  const auto t0 = std::chrono::steady_clock::now();
  std::this_thread::sleep_for(std::chrono::duration<double>(duration_s));
  const double r1 = cpu_s(robot.pid()), h1 = cpu_s(hmi.pid());
  const double el = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  Result res;
  const auto rr = robot.wait(30), hr = hmi.wait(30);
  if (!rr || !hr || *rr != 0 || *hr != 0) {
    std::fprintf(stderr, "%s: an agent failed: %s %s\n", tag.c_str(), robot.stderr_text().c_str(),
                 hmi.stderr_text().c_str());
    return res;
  }
  const YAML::Node ow =
      YAML::LoadFile(dir + "/" + tag + "_r.yaml")["robot_agent"]["link"]["one_way_total"];
  res.p50_ms = ow["p50_ms"].as<double>();
  res.p99_ms = ow["p99_ms"].as<double>();
  res.p999_ms = ow["p999_ms"].as<double>();
  res.max_ms = ow["max_ms"].as<double>();
  res.count = ow["count"].as<std::uint64_t>();
  res.robot_cpu_pct = 100.0 * (r1 - r0) / el;
  res.hmi_cpu_pct = 100.0 * (h1 - h0) / el;
  res.ok = true;
  return res;
}

void print(const char* name, const Result& r) {
  std::printf("%-26s %8.3f %8.3f %9.3f %8.3f %8llu %10.1f %8.1f\n", name, r.p50_ms, r.p99_ms,
              r.p999_ms, r.max_ms, static_cast<unsigned long long>(r.count), r.robot_cpu_pct,
              r.hmi_cpu_pct);
}

}  // namespace

int main(int argc, char** argv) {
  const double duration_s = argc > 1 ? std::atof(argv[1]) : 10.0;
  const int rounds = argc > 2 ? std::atoi(argv[2]) : 2;
  const std::string dir = satyrr::testing::make_temp_dir("bench-security");
  if (!pki(dir, {"init"}) || !pki(dir, {"host", "robot", "bench"}) ||
      !pki(dir, {"host", "hmi", "bench"}) ||
      !pki(dir, {"export", "robot", "bench", dir + "/robot"}) ||
      !pki(dir, {"export", "hmi", "bench", dir + "/hmi"})) {
    return 1;
  }
  std::printf(
      "command path HMI -> robot, %.0f s per run, %d rounds alternating, loopback (builtin "
      "transports)\n",
      duration_s, rounds);
  std::printf("%-26s %8s %8s %9s %8s %8s %10s %8s\n", "", "p50_ms", "p99_ms", "p99.9_ms", "max_ms",
              "count", "robot_cpu%", "hmi_cpu%");
  for (int i = 0; i < rounds; ++i) {
    const Result off = run(dir, "off" + std::to_string(i), false, duration_s, 161);
    const Result on = run(dir, "on" + std::to_string(i), true, duration_s, 162);
    if (!off.ok || !on.ok) return 1;
    print(("security off, round " + std::to_string(i + 1)).c_str(), off);
    print(("security on,  round " + std::to_string(i + 1)).c_str(), on);
  }
  return 0;
}
