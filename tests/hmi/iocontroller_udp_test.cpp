// hmi_agent's I/O-controller client against the simulator process over real UDP on
// 127.0.0.1, with one lost, one late and one corrupted sensor datagram injected.
#include <gtest/gtest.h>

#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <time.h>
#include <unistd.h>

#include <cstdio>
#include <string>

#include "satyrr/common/clock.hpp"
#include "satyrr/hmi/hmi_pipeline.hpp"
#include "satyrr/hmi_io/iocontroller_client.hpp"

extern char** environ;
using namespace satyrr::hmi_io;

namespace {
struct SimProcess {
  pid_t pid = -1;
  FILE* out = nullptr;
  int port = 0;
  SimProcess(std::vector<std::string> args) {
    int p[2];
    if (::pipe(p) != 0) return;
    posix_spawn_file_actions_t fa;
    posix_spawn_file_actions_init(&fa);
    posix_spawn_file_actions_adddup2(&fa, p[1], 1);
    posix_spawn_file_actions_addclose(&fa, p[0]);
    std::vector<char*> argv;
    args.insert(args.begin(), SATYRR_IOSIM_EXE);
    for (auto& a : args) argv.push_back(a.data());
    argv.push_back(nullptr);
    if (posix_spawn(&pid, SATYRR_IOSIM_EXE, &fa, nullptr, argv.data(), environ) != 0) pid = -1;
    posix_spawn_file_actions_destroy(&fa);
    ::close(p[1]);
    out = ::fdopen(p[0], "r");
    char line[64] = {};
    // One line only: a scanf format ending in whitespace would wait for the next line.
    if (pid > 0 && out && std::fgets(line, sizeof line, out) && std::sscanf(line, "port %d", &port) != 1) port = 0;
  }
  std::string rest() {
    std::string s;
    char buf[256];
    while (out && std::fgets(buf, sizeof buf, out)) s += buf;
    return s;
  }
  ~SimProcess() {
    if (pid > 0) {
      ::kill(pid, SIGTERM);
      ::waitpid(pid, nullptr, 0);
    }
    if (out) std::fclose(out);
  }
};
}  // namespace

TEST(IoControllerUdp, client_and_simulator_exchange_frames_and_count_lost_late_corrupted) {
  SimProcess sim({"--devices", SATYRR_SOURCE_DIR "/deploy/config/hmi_devices.yaml", "--pilot",
                  SATYRR_SOURCE_DIR "/deploy/config/pilots/pilot_b.yaml", "--port", "0", "--duration-s", "1.2",
                  "--drop-seq", "200", "--late-seq", "300", "--corrupt-seq", "400"});
  ASSERT_GT(sim.pid, 0);
  ASSERT_GT(sim.port, 0) << "simulator did not report its port";
  IoControllerConfig cfg;
  cfg.remote_port = static_cast<std::uint16_t>(sim.port);
  cfg.local_port = 0;
  cfg.max_age_s = 0.05;
  IoControllerClient client(cfg);
  satyrr::hmi::HmiRawSample s, good;
  int ok = 0, stale_after_end = 0;
  std::int64_t deadline = satyrr::mono_now_ns();
  for (int k = 0; k < 1500; ++k) {
    const std::int64_t now = satyrr::mono_now_ns();
    const auto st = client.read(s, now);
    if (st == DeviceStatus::kOk) {
      ++ok;
      good = s;
    }
    if (k > 1400 && st == DeviceStatus::kStale) ++stale_after_end;
    client.write({12.0, -7.5}, true, now);
    deadline += 1'000'000;
    const timespec ts = satyrr::to_timespec(deadline);
    ::clock_nanosleep(CLOCK_MONOTONIC, TIMER_ABSTIME, &ts, nullptr);
  }
  const auto c = client.counters();
  EXPECT_GT(ok, 600) << "valid sensor frames should flow at ~1 kHz";
  EXPECT_EQ(c.corrupted, 1u) << "the corrupted datagram must be refused by its CRC";
  EXPECT_EQ(c.late, 1u) << "the late datagram must be recognised and dropped";
  EXPECT_EQ(c.lost, 2u) << "seq 200 dropped, seq 400 unusable; the late seq 300 filled its gap";
  EXPECT_GT(client.last_echo_command_seq(), 100u) << "the simulator must echo our commands";
  EXPECT_TRUE(good.valid);
  EXPECT_GT(good.actuator_length_m[0], 0.5);
  EXPECT_FALSE(s.valid) << "a stale sample must be marked invalid";
  EXPECT_GT(stale_after_end, 50) << "once the controller stops, the client reports stale";
  const std::string summary = sim.rest();
  EXPECT_NE(summary.find("last_force 12.000 -7.500"), std::string::npos) << summary;
}
