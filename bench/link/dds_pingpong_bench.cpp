// Benchmark (prints figures, asserts nothing): the command latency the link monitor reports
// inside the running agents, side by side with a bare Fast DDS ping-pong using the same QoS
// profile (command_writer / command_reader: best effort, keep-last 1, data-sharing off,
// satyrr_loopback: UDPv4) and the same payload type (TeleopCommand), and, when `ddsperf`
// (Debian cyclonedds-tools) is installed, CycloneDDS's ping-pong, all run at the same time on
// the same machine; first idle, then under `stress-ng --cpu 2` (normal priority) when it is
// installed. The bare ping-pongs get the agents' scheduling: DDS threads SCHED_FIFO 70 (Fast
// DDS: made on satyrr::agent's DDS set-up thread; ddsperf: started under chrt -f 70), the
// ping loop SCHED_FIFO 80. CPU per process over the measured window, in % of one core.
//   dds_pingpong_bench [duration_s=10]          (runs everything itself)
//   dds_pingpong_bench --pong DOMAIN            (the Fast DDS echo side, started by the bench)
#include <satyrr_msgs/TeleopCommandPubSubTypes.h>
#include <unistd.h>
#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <atomic>
#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <memory>
#include <satyrr_msgs/wire.hpp>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "satyrr/agent/dds_setup_thread.hpp"
#include "satyrr/common/clock.hpp"
#include "satyrr/common/histogram.hpp"
#include "satyrr/common/loop_timer.hpp"
#include "satyrr/common/realtime.hpp"
#include "satyrr/dds/participant.hpp"
#include "satyrr/dds/sample_listener.hpp"
#include "satyrr/testing/process.hpp"

namespace {

namespace fdds = eprosima::fastdds::dds;
namespace msg = satyrr::wire;
using satyrr::testing::ChildProcess;

constexpr const char* kDdsperf = "/usr/bin/ddsperf";
constexpr const char* kStressNg = "/usr/bin/stress-ng";

satyrr::RealtimeConfig agents_realtime() {  // deploy/config/{robot,hmi}.yaml
  satyrr::RealtimeConfig rt;
  rt.sched_fifo_priority = 80;
  rt.dds_sched_fifo_priority = 70;
  rt.lock_memory = false;
  return rt;
}

struct Endpoints {
  std::unique_ptr<satyrr::dds::Participant> p;
  fdds::DataWriter* w = nullptr;
  std::unique_ptr<satyrr::dds::SampleListener<msg::TeleopCommand>> l;
};

// ping -> "bench/ping", pong -> "bench/pong"; same type and QoS as the command stream, made
// on a DDS set-up thread as the agents do.
Endpoints make(int domain, int pid, const char* out_topic, const char* in_topic,
               satyrr::dds::SampleListener<msg::TeleopCommand>::Handler handler) {
  satyrr::dds::DdsConfig cfg;
  cfg.profiles_file = SATYRR_PROFILES_FILE;
  cfg.participant_profile = "satyrr_loopback";
  cfg.domain_id = domain;
  Endpoints e;
  const auto warnings = satyrr::agent::create_dds_entities(agents_realtime(), [&] {
    e.p = std::make_unique<satyrr::dds::Participant>(cfg, "satyrr_bench", pid);
    auto* out = e.p->topic(out_topic, fdds::TypeSupport(new msg::TeleopCommandPubSubType()));
    auto* in = e.p->topic(in_topic, fdds::TypeSupport(new msg::TeleopCommandPubSubType()));
    e.w = e.p->writer(out, "command_writer");
    e.l = std::make_unique<satyrr::dds::SampleListener<msg::TeleopCommand>>(std::move(handler));
    e.p->reader(in, "command_reader", e.l.get());
  });
  for (const auto& w : warnings)
    std::fprintf(stderr, "dds_pingpong_bench: warning: %s\n", w.c_str());
  return e;
}

int pong(int domain) {
  Endpoints* self = nullptr;
  msg::TeleopCommand echo;
  Endpoints e = make(domain, 3, "bench/pong", "bench/ping",
                     [&](const satyrr::dds::Received<msg::TeleopCommand>& r) {
                       echo = r.sample;
                       if (self) self->w->write(&echo);
                     });
  self = &e;
  std::printf("ready\n");
  std::fflush(stdout);
  std::this_thread::sleep_for(std::chrono::seconds(3600));
  return 0;
}

double ms(std::int64_t ns) { return static_cast<double>(ns) * 1e-6; }

// utime + stime of a process, in seconds (all its threads).
double cpu_s(pid_t pid) {
  std::ifstream f("/proc/" + std::to_string(pid) + "/stat");
  std::string s((std::istreambuf_iterator<char>(f)), std::istreambuf_iterator<char>());
  const auto close = s.rfind(')');
  if (close == std::string::npos) return 0.0;
  std::istringstream rest(s.substr(close + 2));
  std::string field;
  double ticks = 0.0;
  for (int i = 3; rest >> field && i <= 15; ++i) {
    if (i == 14 || i == 15) ticks += std::atof(field.c_str());
  }
  return ticks / static_cast<double>(sysconf(_SC_CLK_TCK));
}

struct Row {
  std::string name;
  double p50 = 0, p99 = 0, p999 = -1, max = 0;
  unsigned long long count = 0;
};

// ddsperf ping's per-second lines: "... size 12 mean 42us min 21us 50% 35us 90% 42us 99% 462us
// max 1484us cnt 996" (round trips). One-way = RTT/2: p50 = median of the seconds' 50%, p99
// = median of their 99%, max = the largest; ddsperf gives no p99.9.
bool parse_ddsperf(const std::string& text, Row& row) {
  std::vector<double> p50s, p99s;
  double mx = 0;
  std::istringstream in(text);
  std::string line;
  while (std::getline(in, line)) {
    const auto at50 = line.find(" 50% "), at99 = line.find(" 99% "), atmax = line.find(" max "),
               atcnt = line.find(" cnt ");
    if (at50 == std::string::npos || at99 == std::string::npos || atmax == std::string::npos)
      continue;
    p50s.push_back(std::atof(line.c_str() + at50 + 5));
    p99s.push_back(std::atof(line.c_str() + at99 + 5));
    mx = std::max(mx, std::atof(line.c_str() + atmax + 5));
    if (atcnt != std::string::npos)
      row.count += std::strtoull(line.c_str() + atcnt + 5, nullptr, 10);
  }
  if (p50s.size() < 3) return false;
  p50s.erase(p50s.begin());  // the first second includes discovery
  p99s.erase(p99s.begin());
  std::sort(p50s.begin(), p50s.end());
  std::sort(p99s.begin(), p99s.end());
  row.p50 = p50s[p50s.size() / 2] / 2e3;
  row.p99 = p99s[p99s.size() / 2] / 2e3;
  row.max = mx / 2e3;
  return true;
}

void run(double duration_s, bool loaded, int agent_domain, int bench_domain) {
  const std::string dir = satyrr::testing::make_temp_dir("bench-pingpong");
  std::unique_ptr<ChildProcess> stress;
  if (loaded) {
    stress = std::make_unique<ChildProcess>(
        kStressNg,
        std::vector<std::string>{"--cpu", "2", "--timeout", std::to_string(duration_s + 30) + "s",
                                 "--quiet"},
        dir + "/stress");
    std::this_thread::sleep_for(std::chrono::seconds(1));
  }
  const std::string d = std::to_string(duration_s + 3.0);
  ChildProcess robot(
      SATYRR_ROBOT_AGENT,
      {"-c", SATYRR_CONFIG_DIR "/robot.yaml", "--domain-id", std::to_string(agent_domain),
       "--duration", d, "-q", "--summary-file", dir + "/r.yaml", "--state-dir", dir},
      dir + "/robot");
  ChildProcess hmi(
      SATYRR_HMI_AGENT,
      {"-c", SATYRR_CONFIG_DIR "/hmi.yaml", "--domain-id", std::to_string(agent_domain),
       "--duration", d, "-q", "--summary-file", dir + "/h.yaml"},
      dir + "/hmi");
  ChildProcess echo("/proc/self/exe", {"--pong", std::to_string(bench_domain)}, dir + "/pong");
  const bool cyclone = access(kDdsperf, X_OK) == 0;
  std::unique_ptr<ChildProcess> cy_pong, cy_ping;
  if (cyclone) {
    const std::string cy_domain = std::to_string(bench_domain + 1);
    const std::string secs = std::to_string(static_cast<int>(duration_s) + 2);
    cy_pong = std::make_unique<ChildProcess>(
        "/usr/bin/chrt",
        std::vector<std::string>{"-f", "70", kDdsperf, "-D", secs, "-i", cy_domain, "pong"},
        dir + "/cy_pong");
    cy_ping =
        std::make_unique<ChildProcess>("/usr/bin/chrt",
                                       std::vector<std::string>{"-f", "70", kDdsperf, "-D", secs,
                                                                "-i", cy_domain, "ping", "1000Hz"},
                                       dir + "/cy_ping");
  }

  satyrr::Histogram half_rtt;
  std::atomic<std::int64_t> sent_ns{0};
  std::atomic<std::uint32_t> sent_seq{0};
  Endpoints e = make(bench_domain, 4, "bench/ping", "bench/pong",
                     [&](const satyrr::dds::Received<msg::TeleopCommand>& r) {
                       if (r.sample.header().seq() == sent_seq.load())
                         half_rtt.record((satyrr::mono_now_ns() - sent_ns.load()) / 2);
                     });
  std::this_thread::sleep_for(std::chrono::seconds(2));  // discovery on all sides
  const pid_t pids[] = {robot.pid(), hmi.pid(), echo.pid(), getpid()};
  double cpu0[4];
  for (int i = 0; i < 4; ++i) cpu0[i] = cpu_s(pids[i]);
  const std::int64_t t0 = satyrr::mono_now_ns();
  std::thread ping_loop([&] {  // the agents' loop scheduling
    auto rt = agents_realtime();
    for (const auto& w : satyrr::apply_realtime(rt))
      std::fprintf(stderr, "dds_pingpong_bench: warning: %s\n", w.c_str());
    msg::TeleopCommand ping;
    satyrr::LoopTimer timer(1'000'000);
    timer.start();
    const std::int64_t end = satyrr::mono_now_ns() + static_cast<std::int64_t>(duration_s * 1e9);
    std::uint32_t seq = 0;
    while (satyrr::mono_now_ns() < end) {
      timer.wait();
      ping.header().seq(++seq);
      sent_seq.store(seq);
      sent_ns.store(satyrr::mono_now_ns());
      e.w->write(&ping);
      timer.finish_step();
    }
  });
  ping_loop.join();
  const double window_s = static_cast<double>(satyrr::mono_now_ns() - t0) * 1e-9;
  double cpu_pct[4];
  for (int i = 0; i < 4; ++i) cpu_pct[i] = 100.0 * (cpu_s(pids[i]) - cpu0[i]) / window_s;
  echo.signal(SIGTERM);
  echo.wait(5);
  const auto rr = robot.wait(duration_s + 30), hr = hmi.wait(duration_s + 30);
  e.p.reset();
  Row cy{"CycloneDDS ddsperf ping-pong, RTT/2 (1)"};
  bool cy_ok = false;
  if (cyclone) {
    cy_ping->wait(duration_s + 10);
    cy_pong->wait(duration_s + 10);
    cy_ok = parse_ddsperf(cy_ping->stdout_text(), cy);
  }
  if (stress) {
    stress->signal(SIGTERM);
    stress->wait(10);
  }
  if (!rr || !hr) {
    std::fprintf(stderr, "an agent did not stop\n");
    return;
  }
  const YAML::Node ow = YAML::LoadFile(dir + "/r.yaml")["robot_agent"]["link"]["one_way_total"];
  std::printf(
      "\n== %s: command latency, %.0f s at 1 kHz, TeleopCommand, best effort keep-last 1, "
      "data-sharing off\n",
      loaded ? "under stress-ng --cpu 2" : "idle", duration_s);
  std::printf("%-46s %9s %9s %9s %9s %8s\n", "", "p50_ms", "p99_ms", "p99.9_ms", "max_ms", "count");
  const Row rows[] = {
      {"link monitor one-way (robot_agent, HMI->robot)", ow["p50_ms"].as<double>(),
       ow["p99_ms"].as<double>(), ow["p999_ms"].as<double>(), ow["max_ms"].as<double>(),
       ow["count"].as<unsigned long long>()},
      {"bare Fast DDS ping-pong, RTT/2", ms(half_rtt.quantile(0.5)), ms(half_rtt.quantile(0.99)),
       ms(half_rtt.quantile(0.999)), ms(half_rtt.max()),
       static_cast<unsigned long long>(half_rtt.count())},
  };
  for (const Row& r : rows) {
    std::printf("%-46s %9.3f %9.3f %9.3f %9.3f %8llu\n", r.name.c_str(), r.p50, r.p99, r.p999,
                r.max, r.count);
  }
  if (cy_ok) {
    std::printf("%-46s %9.3f %9.3f %9s %9.3f %8llu\n", cy.name.c_str(), cy.p50, cy.p99, "n/a",
                cy.max, cy.count);
  } else {
    std::printf("%-46s %s\n", "CycloneDDS ddsperf ping-pong",
                cyclone ? "(no figures parsed)" : "(ddsperf not installed)");
  }
  std::printf("monitor / bare Fast DDS: p50 %.2fx  p99 %.2fx  p99.9 %.2fx\n",
              rows[0].p50 / rows[1].p50, rows[0].p99 / rows[1].p99, rows[0].p999 / rows[1].p999);
  std::printf(
      "CPU over %.1f s, %% of one core: robot_agent %.1f  hmi_agent %.1f  bare pong %.1f  bare "
      "ping "
      "(this process) %.1f\n",
      window_s, cpu_pct[0], cpu_pct[1], cpu_pct[2], cpu_pct[3]);
}

}  // namespace

int main(int argc, char** argv) {
  if (argc > 2 && std::strcmp(argv[1], "--pong") == 0) return pong(std::atoi(argv[2]));
  const double duration_s = argc > 1 ? std::atof(argv[1]) : 10.0;
  run(duration_s, false, 151, 152);
  if (access(kStressNg, X_OK) == 0) {
    run(duration_s, true, 154, 155);
  } else {
    std::printf("\n(stress-ng not installed: no loaded run; deploy/install-deps.sh installs it)\n");
  }
  std::printf(
      "(1) ddsperf reports per-second RTT percentiles: p50 and p99 are the medians of the "
      "seconds', "
      "max the largest; no p99.9.\n(the monitor's own cost per sample: link_monitor_cost_bench)\n");
  return 0;
}
