#pragma once
// In-process CAN bus in simulated time, with four simulated Mini Cheetah firmwares
// (robot_io::SimMiniCheetahFirmware) attached; the motor manager drives it exactly as it
// drives SocketCAN.
//
//   send(f) at t = clock.now():  dropped with drop_probability, else delivered to the
//     firmware addressed by f.id at t + latency (a frame for no attached motor is counted
//     and discarded).
//   delivery at t_d:             the firmware handles it (motor mode, command, zero) and
//     answers; the reply is dropped with drop_probability, else reaches the master at
//     t_d + latency (stamped with that time). A silent motor hears nothing, answers nothing.
//   receive(f, deadline):        processes every event due by `deadline`, in time order,
//     and returns the first reply due by then; kTimeout immediately when none is. It never
//     sleeps or reads a wall clock: `deadline` is in the clock's time base.
//   After firmware state changed (and in service()), every firmware's torque law
//     tau = clamp(kp (p_des - p) + kd (v_des - v) + t_ff) is evaluated on the joints' state,
//     including its own CAN timeout (no frame for timeout_s: zero command, the joint goes
//     limp), and applied to the joints.
// Nothing here allocates, locks or throws after construction.
#include <array>
#include <cstdint>
#include <random>

#include "satyrr/robot_io/can_bus.hpp"
#include "satyrr/robot_io/joint_physics.hpp"
#include "satyrr/robot_io/mini_cheetah_motor_set.hpp"
#include "satyrr/robot_io/sim_mini_cheetah_firmware.hpp"
#include "satyrr/robot_sim_io/plant_joints.hpp"
#include "satyrr/robot_sim_io/sim_bus_config.hpp"

namespace satyrr::robot_sim_io {

struct VirtualMotorStats {
  std::uint64_t commands_sent = 0;  // frames the master sent to this motor's id
  std::uint64_t commands_dropped = 0;
  std::uint64_t commands_unheard = 0;  // delivered while the motor was silent
  std::uint64_t replies_sent = 0;      // replies the firmware produced
  std::uint64_t replies_dropped = 0;
  std::uint64_t replies_delivered = 0;  // returned to the master by receive()
};

struct VirtualBusStats {
  std::uint64_t frames_sent = 0;         // by the master
  std::uint64_t frames_delivered = 0;    // to the master
  std::uint64_t unaddressed_frames = 0;  // sent to an id no motor has
  std::uint64_t queue_full = 0;          // send() refused: too many frames in flight
  std::array<VirtualMotorStats, robot::kMotorCount> motors{};
};

class VirtualCanBus final : public robot_io::CanBus {
 public:
  // Firmware i answers channels[i].can_id with channels[i].ranges. `joints` and `clock`
  // must outlive the bus. Throws std::invalid_argument on a bad probability or latency.
  VirtualCanBus(robot_io::JointPhysics& joints, const SimClock& clock,
                const robot_io::MotorManagerConfig& motors, const SimBusConfig& config);

  robot_io::CanIoStatus send(const robot_io::CanFrame& frame) noexcept override;
  robot_io::CanIoStatus receive(robot_io::CanFrame& frame,
                                std::int64_t deadline_mono_ns) noexcept override;
  std::uint32_t bus_faults() const noexcept override { return faults_; }
  void clear_bus_faults() noexcept override { faults_ = 0; }
  std::int64_t now_mono_ns() const noexcept override { return clock_.now_mono_ns(); }

  // Delivers the command frames due by now_mono_ns and re-evaluates every firmware's torque
  // law (its timeout included). Call once per simulation step (FrameLevelSimDevices::tick).
  void service(std::int64_t now_mono_ns) noexcept;
  // Fault injection: a silent motor is cut off the bus (its firmware keeps running).
  void set_silent(robot::Motor m, bool silent) noexcept { silent_[robot::index(m)] = silent; }

  const VirtualBusStats& stats() const { return stats_; }
  const robot_io::SimMiniCheetahFirmware& firmware(robot::Motor m) const {
    return firmware_[robot::index(m)];
  }
  std::size_t in_flight() const { return count_; }

 private:
  struct InFlight {
    std::int64_t due_ns = 0;
    std::uint64_t order = 0;  // FIFO among equal due times
    robot_io::CanFrame frame;
    int motor = -1;  // addressed (to a firmware) or answering (to the master)
    bool to_master = false;
  };
  static constexpr std::size_t kCapacity = 64;

  bool dropped() noexcept;
  bool push(const InFlight& e) noexcept;
  int earliest() const noexcept;  // index into queue_, -1 when empty
  void deliver_to_firmware(const InFlight& e) noexcept;
  void apply_torques(std::int64_t now_mono_ns) noexcept;

  robot_io::JointPhysics& joints_;
  const SimClock& clock_;
  std::uint32_t master_id_;
  std::array<robot_io::SimMiniCheetahFirmware, robot::kMotorCount> firmware_;
  std::int64_t latency_ns_;
  double drop_probability_;
  std::mt19937_64 rng_;
  std::uniform_real_distribution<double> uniform_{0.0, 1.0};
  std::array<InFlight, kCapacity> queue_{};
  std::size_t count_ = 0;
  std::uint64_t next_order_ = 0;
  std::array<bool, robot::kMotorCount> silent_{};
  std::uint32_t faults_ = 0;
  VirtualBusStats stats_;
};

}  // namespace satyrr::robot_sim_io
