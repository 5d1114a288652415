// Benchmark (prints figures, asserts nothing): loop wake-up lateness of both agents, running
// as processes in loopback, side by side with a bare clock_nanosleep loop at 1 kHz measured
// in this process during the same run with the same real-time settings.
//   loop_lateness_bench [duration_s=10] [sched_fifo_priority=80]
#include <yaml-cpp/yaml.h>

#include <cstdio>
#include <cstdlib>
#include <string>
#include <thread>

#include "satyrr/common/clock.hpp"
#include "satyrr/common/loop_timer.hpp"
#include "satyrr/common/realtime.hpp"
#include "satyrr/testing/process.hpp"

namespace {

void row(const char* name, double rate_hz, double p50, double p99, double max, double overruns) {
  std::printf("%-28s %8.0f %10.1f %10.1f %10.1f %9.0f\n", name, rate_hz, p50, p99, max, overruns);
}

}  // namespace

int main(int argc, char** argv) {
  const double duration_s = argc > 1 ? std::atof(argv[1]) : 10.0;
  const int priority = argc > 2 ? std::atoi(argv[2]) : 80;
  const std::string dir = satyrr::testing::make_temp_dir("bench-loop");
  const std::string d = std::to_string(duration_s);
  const std::string dom = "150";
  std::printf(
      "loop wake-up lateness, %.0f s, SCHED_FIFO priority %d (agents: deploy/config/*.yaml)\n",
      duration_s, priority);
  satyrr::testing::ChildProcess robot(
      SATYRR_ROBOT_AGENT,
      {"-c", SATYRR_CONFIG_DIR "/robot.yaml", "--domain-id", dom, "--duration", d, "-q",
       "--summary-file", dir + "/r.yaml", "--state-dir", dir},
      dir + "/robot");
  satyrr::testing::ChildProcess hmi(SATYRR_HMI_AGENT,
                                    {"-c", SATYRR_CONFIG_DIR "/hmi.yaml", "--domain-id", dom,
                                     "--duration", d, "-q", "--summary-file", dir + "/h.yaml"},
                                    dir + "/hmi");
  satyrr::LoopStats bare;
  std::thread t([&] {
    satyrr::RealtimeConfig rt;
    rt.sched_fifo_priority = priority;
    for (const auto& w : satyrr::apply_realtime(rt))
      std::fprintf(stderr, "bare loop: %s\n", w.c_str());
    satyrr::LoopTimer timer(1'000'000);
    timer.start();
    const std::int64_t end = satyrr::mono_now_ns() + static_cast<std::int64_t>(duration_s * 1e9);
    while (satyrr::mono_now_ns() < end) {
      timer.wait();
      timer.finish_step();
    }
    bare = timer.stats();
  });
  t.join();
  const auto rr = robot.wait(duration_s + 30);
  const auto hr = hmi.wait(duration_s + 30);
  if (!rr || !hr || *rr != 0 || *hr != 0) {
    std::fprintf(stderr, "an agent failed:\n%s\n%s\n", robot.stderr_text().c_str(),
                 hmi.stderr_text().c_str());
    return 1;
  }
  std::printf("%-28s %8s %10s %10s %10s %9s\n", "loop", "rate_hz", "p50_us", "p99_us", "max_us",
              "overruns");
  row("bare clock_nanosleep", 1000, static_cast<double>(bare.lateness_ns.quantile(0.5)) / 1e3,
      static_cast<double>(bare.lateness_ns.quantile(0.99)) / 1e3,
      static_cast<double>(bare.lateness_ns.max()) / 1e3, static_cast<double>(bare.overruns));
  for (const auto& [name, file, key] : {std::tuple{"hmi_agent", "/h.yaml", "hmi_agent"},
                                        std::tuple{"robot_agent", "/r.yaml", "robot_agent"}}) {
    const YAML::Node l = YAML::LoadFile(dir + file)[key]["loop"];
    row(name, l["rate_hz"].as<double>(), l["lateness_us_p50"].as<double>(),
        l["lateness_us_p99"].as<double>(), l["lateness_us_max"].as<double>(),
        l["overruns"].as<double>());
  }
  return 0;
}
