// satyrr_sim_motors: four simulated Mini Cheetah actuators answering on a real CAN
// interface (vcan0 in tests), so the robot agent's motor manager runs against them over
// real SocketCAN. The joints are IndependentJoints (inertia + viscous damping) stepped
// every --period-s; each firmware applies its own CAN timeout (zero torque after it).
// Fault injection: --silent-id N --silent-after K makes motor N stop answering after K
// command frames. Firmware build: --position-max-rad (P_MAX, 12.5 stock) and
// --position-beyond-max wrap|saturate (the stock float_to_uint wraps the reply position
// beyond P_MAX, a clamping build saturates it: mini_cheetah_codec.hpp).
// Prints "ready" once bound, and per-motor counters on SIGTERM/SIGINT.
#include <CLI/CLI.hpp>
#include <atomic>
#include <csignal>
#include <cstdio>
#include <vector>

#include "satyrr/common/clock.hpp"
#include "satyrr/robot_io/joint_physics.hpp"
#include "satyrr/robot_io/sim_mini_cheetah_firmware.hpp"
#include "satyrr/robot_io/socketcan_bus.hpp"

namespace {
std::atomic<bool> g_stop{false};
void on_signal(int) { g_stop.store(true); }
}  // namespace

int main(int argc, char** argv) {
  using namespace satyrr::robot_io;
  CLI::App app{"simulated Mini Cheetah motors on a CAN interface"};
  std::string interface = "vcan0";
  std::vector<unsigned> ids{1, 2, 3, 4};
  unsigned master_id = 0;
  double period_s = 0.001;
  double firmware_timeout_s = 0.5;
  unsigned silent_id = 0;
  std::uint64_t silent_after = 0;
  double inertia = 0.01;
  double damping = 0.05;
  MotorRanges ranges;
  std::string beyond = "wrap";
  app.add_option("--interface", interface, "CAN interface");
  app.add_option("--ids", ids, "motor CAN ids (4, in robot::Motor order)")->expected(4);
  app.add_option("--master-id", master_id, "id the replies are sent to");
  app.add_option("--period-s", period_s, "physics step")->check(CLI::PositiveNumber);
  app.add_option("--firmware-timeout-s", firmware_timeout_s, "firmware CAN timeout (0: none)");
  app.add_option("--silent-id", silent_id, "motor that stops answering (0: none)");
  app.add_option("--silent-after", silent_after,
                 "commands after which --silent-id stops answering");
  app.add_option("--inertia", inertia, "joint inertia kg m^2")->check(CLI::PositiveNumber);
  app.add_option("--damping", damping, "joint viscous damping N m s");
  app.add_option("--position-max-rad", ranges.position_max_rad, "firmware P_MAX")
      ->check(CLI::PositiveNumber);
  app.add_option("--position-beyond-max", beyond,
                 "reply position beyond P_MAX: wrap (stock) or saturate")
      ->check(CLI::IsMember({"wrap", "saturate"}));
  CLI11_PARSE(app, argc, argv);
  ranges.position_beyond_max =
      beyond == "saturate" ? PositionBeyondRange::kSaturate : PositionBeyondRange::kWrap;

  std::signal(SIGTERM, on_signal);
  std::signal(SIGINT, on_signal);
  std::vector<CanFilter> filters;
  std::vector<SimMiniCheetahFirmware> motors;
  for (unsigned id : ids) {
    filters.push_back(CanFilter{id, 0x7FF});
    motors.emplace_back(static_cast<std::uint8_t>(id), master_id, ranges, firmware_timeout_s);
  }
  try {
    SocketCanBus bus(interface, filters);
    IndependentJoints joints(inertia, damping);
    std::printf("ready\n");
    std::fflush(stdout);
    const auto period_ns = static_cast<std::int64_t>(period_s * 1e9);
    std::int64_t next_step = satyrr::mono_now_ns() + period_ns;
    std::uint64_t dropped = 0;
    while (!g_stop.load()) {
      CanFrame in;
      if (bus.receive(in, next_step) == CanIoStatus::kOk) {
        const JointStates s = joints.read();
        for (std::size_t i = 0; i < motors.size(); ++i) {
          CanFrame reply;
          if (!motors[i].on_frame(in, satyrr::mono_now_ns(), s[i], reply)) continue;
          if (motors[i].can_id() == silent_id && motors[i].stats().commands > silent_after) {
            ++dropped;
            continue;
          }
          bus.send(reply);
        }
      }
      const std::int64_t now = satyrr::mono_now_ns();
      if (now >= next_step) {
        const JointStates s = joints.read();
        std::array<double, 4> tau{};
        for (std::size_t i = 0; i < motors.size(); ++i) tau[i] = motors[i].torque_nm(s[i], now);
        joints.apply_torques(tau, period_s);
        next_step += period_ns;
        if (next_step < now) next_step = now + period_ns;  // slow guest: do not spiral
      }
    }
    for (const auto& m : motors) {
      const auto& st = m.stats();
      std::printf(
          "motor %u frames=%llu commands=%llu enters=%llu exits=%llu zeros=%llu timeouts=%llu "
          "motor_mode=%d\n",
          unsigned{m.can_id()}, static_cast<unsigned long long>(st.frames),
          static_cast<unsigned long long>(st.commands), static_cast<unsigned long long>(st.enters),
          static_cast<unsigned long long>(st.exits), static_cast<unsigned long long>(st.zeros),
          static_cast<unsigned long long>(st.timeouts), m.motor_mode() ? 1 : 0);
    }
    std::printf("dropped_replies=%llu\n", static_cast<unsigned long long>(dropped));
  } catch (const std::exception& e) {
    std::fprintf(stderr, "satyrr_sim_motors: %s\n", e.what());
    return 2;
  }
  return 0;
}
