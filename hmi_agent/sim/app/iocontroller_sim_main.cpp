// satyrr_iocontroller_sim: a stand-in for the lab's I/O controller that speaks UDP protocol
// v1 (hmi_agent/io/IOCONTROLLER_PROTOCOL.md). It runs the simulated pilot in real time at
// --rate-hz, sends a sensor frame per tick and applies the force commands it receives.
// Without --peer-port it sends to the source address of the latest command (so a client can
// use an ephemeral port). Prints "port N" once bound, and a summary line at exit.
// Fault injection by sensor sequence number: --drop-seq, --late-seq (sent after seq+1),
// --corrupt-seq (one payload byte flipped after the CRC was computed).
#include <arpa/inet.h>
#include <netinet/in.h>
#include <sys/socket.h>
#include <time.h>
#include <unistd.h>

#include <CLI/CLI.hpp>
#include <algorithm>
#include <cstdio>
#include <vector>

#include "satyrr/common/clock.hpp"
#include "satyrr/common/unique_fd.hpp"
#include "satyrr/hmi/hmi_config_yaml.hpp"
#include "satyrr/hmi_io/iocontroller_protocol.hpp"
#include "satyrr/hmi_sim/pilot_script_yaml.hpp"
#include "satyrr/hmi_sim/simulated_pilot.hpp"

using namespace satyrr;

int main(int argc, char** argv) {
  CLI::App app{"SATYRR HMI I/O-controller simulator (UDP protocol v1)"};
  std::string devices = "deploy/config/hmi_devices.yaml",
              pilot_path = "deploy/config/pilots/pilot_b.yaml", script_path;
  int port = 47100, peer_port = 0;
  std::string peer_host = "127.0.0.1";
  double rate_hz = 1000.0, duration_s = 0.0;
  std::vector<std::uint32_t> drop, late, corrupt;
  app.add_option("--devices", devices, "hmi_devices.yaml");
  app.add_option("--pilot", pilot_path, "pilot profile YAML");
  app.add_option("--script", script_path, "pilot script YAML (default: stand upright)");
  app.add_option("--port", port, "UDP port to listen on (0: any)");
  app.add_option("--peer-host", peer_host);
  app.add_option("--peer-port", peer_port,
                 "send sensor frames here (0: to the latest command's source)");
  app.add_option("--rate-hz", rate_hz)->check(CLI::Range(1.0, 5000.0));
  app.add_option("--duration-s", duration_s, "stop after this long (0: run until killed)");
  app.add_option("--drop-seq", drop, "sensor seqs not to send");
  app.add_option("--late-seq", late, "sensor seqs to send after the next one");
  app.add_option("--corrupt-seq", corrupt, "sensor seqs to corrupt");
  CLI11_PARSE(app, argc, argv);

  try {
    auto top = config::ConfigSection::load_file(devices);
    const hmi::HmiConfig cfg = hmi::parse_hmi_config(top, hmi::load_pilot_profile(pilot_path));
    const auto script = script_path.empty()
                            ? hmi_sim::PilotScript{}.then(0.0, 0.0)
                            : hmi_sim::load_pilot_script(script_path, cfg.pilot.pivot_height_m);
    hmi_sim::SimulatedPilot pilot(cfg, {}, script);

    const UniqueFd socket_fd(::socket(AF_INET, SOCK_DGRAM | SOCK_NONBLOCK, 0));
    const int fd = socket_fd.get();
    sockaddr_in local{};
    local.sin_family = AF_INET;
    local.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
    local.sin_port = htons(static_cast<std::uint16_t>(port));
    if (fd < 0 || ::bind(fd, reinterpret_cast<sockaddr*>(&local), sizeof local) != 0) {
      std::perror("iocontroller_sim: bind");
      return 2;
    }
    socklen_t len = sizeof local;
    ::getsockname(fd, reinterpret_cast<sockaddr*>(&local), &len);
    std::printf("port %u\n", ntohs(local.sin_port));
    std::fflush(stdout);

    sockaddr_in peer{};
    bool have_peer = false;
    if (peer_port > 0) {
      peer.sin_family = AF_INET;
      peer.sin_port = htons(static_cast<std::uint16_t>(peer_port));
      ::inet_pton(AF_INET, peer_host.c_str(), &peer.sin_addr);
      have_peer = true;
    }
    const auto has = [](const std::vector<std::uint32_t>& v, std::uint32_t s) {
      return std::find(v.begin(), v.end(), s) != v.end();
    };
    const std::int64_t period_ns = static_cast<std::int64_t>(1e9 / rate_hz);
    const std::int64_t t0 = mono_now_ns();
    std::int64_t deadline = t0;
    std::uint32_t seq = 0, echo = 0, commands = 0, bad_commands = 0;
    std::array<float, 2> force{};
    std::array<std::uint8_t, hmi_io::kSensorFrameSize> held{};
    bool holding = false;
    while (duration_s <= 0.0 || static_cast<double>(mono_now_ns() - t0) * 1e-9 < duration_s) {
      std::array<std::uint8_t, 128> buf;
      for (;;) {
        sockaddr_in src{};
        socklen_t sl = sizeof src;
        const ssize_t n =
            ::recvfrom(fd, buf.data(), buf.size(), 0, reinterpret_cast<sockaddr*>(&src), &sl);
        if (n < 0) break;
        hmi_io::CommandFrame c;
        if (hmi_io::decode_command({buf.data(), static_cast<std::size_t>(n)}, c) !=
            hmi_io::DecodeStatus::kOk) {
          ++bad_commands;
          continue;
        }
        ++commands;
        if (c.seq > echo) {
          echo = c.seq;
          const bool on = c.flags & hmi_io::kCommandEnableDrives;
          force = {on ? std::clamp(c.force_n[0], -100.0f, 100.0f) : 0.0f,
                   on ? std::clamp(c.force_n[1], -100.0f, 100.0f) : 0.0f};
        }
        if (peer_port == 0) {
          peer = src;
          have_peer = true;
        }
      }
      pilot.set_actuator_forces(force[0], force[1]);
      pilot.advance(1.0 / rate_hz);
      const auto raw = pilot.raw_sample(0, 0);
      hmi_io::SensorFrame f;
      f.status = hmi_io::kStatusCellsOk | hmi_io::kStatusActuatorsOk | hmi_io::kStatusDrivesEnabled;
      f.seq = ++seq;
      f.sample_stamp_ns = mono_now_ns();
      f.echo_command_seq = echo;
      for (std::size_t i = 0; i < 6; ++i) f.load_cell[i] = static_cast<float>(raw.load_cell_v[i]);
      f.actuator_length_m = {static_cast<float>(raw.actuator_length_m[0]),
                             static_cast<float>(raw.actuator_length_m[1])};
      std::array<std::uint8_t, hmi_io::kSensorFrameSize> out;
      hmi_io::encode_sensor(f, out);
      if (has(corrupt, seq)) out[30] ^= 0x01;
      if (have_peer && !has(drop, seq)) {
        if (has(late, seq)) {
          held = out;
          holding = true;
        } else {
          ::sendto(fd, out.data(), out.size(), 0, reinterpret_cast<sockaddr*>(&peer), sizeof peer);
          if (holding) {
            ::sendto(fd, held.data(), held.size(), 0, reinterpret_cast<sockaddr*>(&peer),
                     sizeof peer);
            holding = false;
          }
        }
      }
      deadline += period_ns;
      const timespec ts = to_timespec(deadline);
      ::clock_nanosleep(CLOCK_MONOTONIC, TIMER_ABSTIME, &ts, nullptr);
    }
    std::printf("sent %u commands %u bad_commands %u last_force %.3f %.3f\n", seq, commands,
                bad_commands, static_cast<double>(force[0]), static_cast<double>(force[1]));
  } catch (const std::exception& e) {
    std::fprintf(stderr, "iocontroller_sim: %s\n", e.what());
    return 1;
  }
  return 0;
}
