// Benchmark (prints figures, asserts nothing): the command latency the link monitor reports
// inside the running agents, side by side with a bare Fast DDS ping-pong using the same QoS
// profile (command_writer / command_reader: best effort, keep-last 1, data-sharing off) and
// the same payload type (TeleopCommand), run at the same time on the same machine.
//   dds_pingpong_bench [duration_s=10]          (runs both agents and a pong process itself)
//   dds_pingpong_bench --pong DOMAIN            (the echo side, started by the bench)
#include <satyrr_msgs/TeleopCommandPubSubTypes.h>
#include <satyrr_msgs/wire.hpp>
#include <yaml-cpp/yaml.h>

#include <atomic>
#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>
#include <thread>

#include "satyrr/common/clock.hpp"
#include "satyrr/common/histogram.hpp"
#include "satyrr/common/loop_timer.hpp"
#include "satyrr/dds/participant.hpp"
#include "satyrr/dds/sample_listener.hpp"
#include "satyrr/testing/process.hpp"

namespace {

namespace fdds = eprosima::fastdds::dds;
namespace msg = satyrr::wire;

struct Endpoints {
  std::unique_ptr<satyrr::dds::Participant> p;
  fdds::DataWriter* w = nullptr;
  std::unique_ptr<satyrr::dds::SampleListener<msg::TeleopCommand>> l;
};

// ping -> "bench/ping", pong -> "bench/pong"; same type and QoS as the command stream.
Endpoints make(int domain, int pid, const char* out_topic, const char* in_topic,
               satyrr::dds::SampleListener<msg::TeleopCommand>::Handler handler) {
  satyrr::dds::DdsConfig cfg;
  cfg.profiles_file = SATYRR_PROFILES_FILE;
  cfg.participant_profile = "satyrr_loopback";
  cfg.domain_id = domain;
  Endpoints e;
  e.p = std::make_unique<satyrr::dds::Participant>(cfg, "satyrr_bench", pid);
  auto* out = e.p->topic(out_topic, fdds::TypeSupport(new msg::TeleopCommandPubSubType()));
  auto* in = e.p->topic(in_topic, fdds::TypeSupport(new msg::TeleopCommandPubSubType()));
  e.w = e.p->writer(out, "command_writer");
  e.l = std::make_unique<satyrr::dds::SampleListener<msg::TeleopCommand>>(std::move(handler));
  e.p->reader(in, "command_reader", e.l.get());
  return e;
}

int pong(int domain) {
  Endpoints* self = nullptr;
  msg::TeleopCommand echo;
  Endpoints e = make(domain, 3, "bench/pong", "bench/ping", [&](const satyrr::dds::Received<msg::TeleopCommand>& r) {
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

}  // namespace

int main(int argc, char** argv) {
  if (argc > 2 && std::strcmp(argv[1], "--pong") == 0) return pong(std::atoi(argv[2]));
  const double duration_s = argc > 1 ? std::atof(argv[1]) : 10.0;
  const int agent_domain = 151, bench_domain = 152;
  const std::string dir = satyrr::testing::make_temp_dir("bench-pingpong");
  const std::string d = std::to_string(duration_s + 2.0);
  satyrr::testing::ChildProcess robot(SATYRR_ROBOT_AGENT, {"-c", SATYRR_CONFIG_DIR "/robot.yaml", "--domain-id",
                                                           std::to_string(agent_domain), "--duration", d, "-q",
                                                           "--summary-file", dir + "/r.yaml", "--state-dir", dir},
                                      dir + "/robot");
  satyrr::testing::ChildProcess hmi(SATYRR_HMI_AGENT, {"-c", SATYRR_CONFIG_DIR "/hmi.yaml", "--domain-id",
                                                       std::to_string(agent_domain), "--duration", d, "-q",
                                                       "--summary-file", dir + "/h.yaml"},
                                    dir + "/hmi");
  satyrr::testing::ChildProcess echo("/proc/self/exe", {"--pong", std::to_string(bench_domain)}, dir + "/pong");

  satyrr::Histogram half_rtt;
  std::atomic<std::int64_t> sent_ns{0};
  std::atomic<std::uint32_t> sent_seq{0};
  Endpoints e = make(bench_domain, 4, "bench/ping", "bench/pong", [&](const satyrr::dds::Received<msg::TeleopCommand>& r) {
    if (r.sample.header().seq() == sent_seq.load()) half_rtt.record((satyrr::mono_now_ns() - sent_ns.load()) / 2);
  });
  std::this_thread::sleep_for(std::chrono::seconds(2));  // discovery on both sides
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
  echo.signal(SIGTERM);
  echo.wait(5);
  const auto rr = robot.wait(duration_s + 30), hr = hmi.wait(duration_s + 30);
  e.p.reset();
  if (!rr || !hr) {
    std::fprintf(stderr, "an agent did not stop\n");
    return 1;
  }
  const YAML::Node ow = YAML::LoadFile(dir + "/r.yaml")["robot_agent"]["link"]["one_way_total"];
  std::printf("command latency, %.0f s at 1 kHz, TeleopCommand, best effort keep-last 1, data-sharing off\n", duration_s);
  std::printf("%-44s %9s %9s %9s %9s %8s\n", "", "p50_ms", "p99_ms", "p99.9_ms", "max_ms", "count");
  std::printf("%-44s %9.3f %9.3f %9.3f %9.3f %8llu\n", "link monitor one-way (robot_agent, HMI->robot)",
              ow["p50_ms"].as<double>(), ow["p99_ms"].as<double>(), ow["p999_ms"].as<double>(), ow["max_ms"].as<double>(),
              static_cast<unsigned long long>(ow["count"].as<std::uint64_t>()));
  std::printf("%-44s %9.3f %9.3f %9.3f %9.3f %8llu\n", "bare Fast DDS ping-pong, RTT/2",
              ms(half_rtt.quantile(0.5)), ms(half_rtt.quantile(0.99)), ms(half_rtt.quantile(0.999)), ms(half_rtt.max()),
              static_cast<unsigned long long>(half_rtt.count()));
  std::printf("(the monitor's own cost per sample: link_monitor_cost_bench)\n");
  return 0;
}
