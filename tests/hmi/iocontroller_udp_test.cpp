// hmi_agent's I/O-controller client against the simulator process over real UDP on
// 127.0.0.1, with one lost, one late and one corrupted sensor datagram injected.
#include <arpa/inet.h>
#include <gtest/gtest.h>
#include <netinet/in.h>
#include <signal.h>
#include <spawn.h>
#include <sys/socket.h>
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
using satyrr::hmi::DeviceStatus;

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
    if (pid > 0 && out && std::fgets(line, sizeof line, out) &&
        std::sscanf(line, "port %d", &port) != 1)
      port = 0;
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
                  SATYRR_SOURCE_DIR "/deploy/config/pilots/pilot_b.yaml", "--port", "0",
                  "--duration-s", "1.2", "--drop-seq", "200", "--late-seq", "300", "--corrupt-seq",
                  "400"});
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

namespace {
// A stand-in controller: a UDP socket on 127.0.0.1 that sends handcrafted sensor datagrams
// to the client.
struct FakeController {
  int fd = -1;
  std::uint16_t port = 0;
  FakeController() {
    fd = ::socket(AF_INET, SOCK_DGRAM | SOCK_CLOEXEC, 0);
    sockaddr_in a{};
    a.sin_family = AF_INET;
    a.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
    ::bind(fd, reinterpret_cast<sockaddr*>(&a), sizeof a);
    socklen_t len = sizeof a;
    ::getsockname(fd, reinterpret_cast<sockaddr*>(&a), &len);
    port = ntohs(a.sin_port);
  }
  ~FakeController() { ::close(fd); }
  void send(std::uint16_t to_port, std::uint32_t seq, float length_m) const {
    SensorFrame f;
    f.status = kStatusCellsOk | kStatusActuatorsOk;
    f.seq = seq;
    f.actuator_length_m = {length_m, length_m};
    std::array<std::uint8_t, kSensorFrameSize> b;
    encode_sensor(f, b);
    sockaddr_in a{};
    a.sin_family = AF_INET;
    a.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
    a.sin_port = htons(to_port);
    ::sendto(fd, b.data(), b.size(), 0, reinterpret_cast<sockaddr*>(&a), sizeof a);
  }
};
}  // namespace

TEST(IoControllerUdp,
     client_follows_a_wrapping_stream_rejects_garbage_and_accepts_a_reboot_after_the_silence) {
  FakeController ctl;
  IoControllerConfig cfg;
  cfg.remote_port = ctl.port;
  cfg.local_port = 0;
  cfg.max_age_s = 0.02;
  cfg.stream_epoch_silence_s = 0.2;
  IoControllerClient client(cfg);
  satyrr::hmi::HmiRawSample s;
  std::int64_t t = 1'000'000'000;
  auto read_after = [&](std::uint32_t seq, float len, std::int64_t dt_ns) {
    ctl.send(client.local_port(), seq, len);
    ::usleep(2000);
    t += dt_ns;
    return client.read(s, t);
  };
  // Up to and across the wrap.
  for (std::uint32_t seq = 0xFFFFFFFDu; seq != 2u; ++seq) {
    ASSERT_EQ(read_after(seq, 0.5f, 1'000'000), DeviceStatus::kOk) << seq;
  }
  EXPECT_FLOAT_EQ(static_cast<float>(s.actuator_length_m[0]), 0.5f);
  // One garbage 0xFFFFFFFF (far behind 1): not used, counted late (in the window).
  EXPECT_EQ(read_after(0xFFFFFFFFu, 9.0f, 1'000'000), DeviceStatus::kNoData);
  EXPECT_EQ(read_after(2u, 0.6f, 1'000'000), DeviceStatus::kOk);
  EXPECT_FLOAT_EQ(static_cast<float>(s.actuator_length_m[0]), 0.6f);
  // Reboot without silence: counted as rejected, the sample goes stale.
  EXPECT_EQ(read_after(100'000u, 0.0f, 1'000'000), DeviceStatus::kNoData);
  EXPECT_EQ(read_after(3u, 0.6f, 1'000'000), DeviceStatus::kOk);
  EXPECT_EQ(read_after(0x80000000u, 0.0f, 30'000'000), DeviceStatus::kStale);
  EXPECT_FALSE(s.valid);
  auto c = client.counters();
  EXPECT_EQ(c.rejected, 2u);
  EXPECT_EQ(c.late, 1u);
  EXPECT_EQ(c.epochs, 0u);
  EXPECT_EQ(c.lost, 0u);
  // Reboot after the silence (0.2 s since the last datagram used): a new epoch from seq 1.
  EXPECT_EQ(read_after(1u, 0.7f, 300'000'000), DeviceStatus::kOk);
  EXPECT_FLOAT_EQ(static_cast<float>(s.actuator_length_m[0]), 0.7f);
  EXPECT_EQ(read_after(2u, 0.8f, 1'000'000), DeviceStatus::kOk);
  c = client.counters();
  EXPECT_EQ(c.epochs, 1u);
  EXPECT_EQ(c.rejected, 2u);
  EXPECT_EQ(c.received, 12u);
}
