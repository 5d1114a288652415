#pragma once
// robot::MotorSet over a CanBus speaking the Mini Cheetah protocol.
//
// enable(): per motor, enter motor mode (retried) and wait for its reply; optionally set
//   the position zero, guarded by config and only while the motor reports standstill.
// cycle(): drain late frames, send one command per motor, collect one reply per motor
//   until now + reply_deadline. A motor without a reply this cycle counts a missed reply;
//   after fault_after_missed consecutive misses (<= 3) it gets kMotorFaultNoReply, which
//   latches until the next enable().
// disable(): a zero command (kp = kd = t = 0) to every motor, then exit motor mode.
// Joint <-> motor mapping per motor: motor = direction * (joint - offset) for positions,
// motor = direction * joint for velocities and torques.
// Positions beyond the firmware's +-P_MAX: every reply goes through the motor's
// PositionTracker (position_tracker.hpp: multi-turn tracking when the build wraps, velocity
// integration at the rail when it saturates, MotorRanges::position_beyond_max), so the
// reading's position is continuous over any distance; the trackers restart at enable().
// A reply stream the configured behaviour cannot produce latches kMotorFaultBadReply.
// The constructor runs the CAN budget check and throws when it fails.
#include <array>
#include <cstdint>
#include <string>

#include "satyrr/robot/motor_set.hpp"
#include "satyrr/robot_io/can_bus.hpp"
#include "satyrr/robot_io/mini_cheetah_codec.hpp"
#include "satyrr/robot_io/position_tracker.hpp"

namespace satyrr::robot_io {

struct MotorChannelConfig {
  std::string name;  // for messages
  std::uint32_t can_id = 1;
  MotorRanges ranges;
  double direction = 1.0;  // +1 or -1
  double offset_rad = 0.0;
};

struct MotorManagerConfig {
  std::array<MotorChannelConfig, robot::kMotorCount> motors{};  // index = robot::Motor
  std::uint32_t master_id = 0;  // replies arrive on this id; byte 0 names the motor
  std::string bus_name = "can0";
  double bitrate_bps = 1e6;
  double max_bus_utilisation = 0.9;
  double cycle_rate_hz = 833.0;
  double reply_deadline_s = 0.0008;
  int fault_after_missed = 3;  // 1..3
  double enable_reply_timeout_s = 0.05;
  int enable_attempts = 3;
  bool zero_on_enable = false;  // guarded: only at standstill
  double zero_max_speed_radps = 0.05;
};

struct MotorChannelStats {
  std::uint64_t commands_sent = 0;
  std::uint64_t replies = 0;
  std::uint64_t missed_replies = 0;
  std::uint64_t late_replies = 0;  // arrived after their cycle's deadline
  std::uint64_t bad_replies = 0;   // undecodable
  std::uint32_t consecutive_missed = 0;
};

class MiniCheetahMotorSet final : public robot::MotorSet {
 public:
  // `bus` must outlive this object. Throws std::invalid_argument on a bad config or a
  // failed CAN budget check.
  MiniCheetahMotorSet(CanBus& bus, const MotorManagerConfig& config);

  void enable() override;
  void disable() noexcept override;
  robot::DeviceStatus cycle(const robot::MotorSetCommand& command, std::int64_t now_mono_ns,
                            robot::MotorSetReading& reading) noexcept override;

  bool enabled() const { return enabled_; }
  const MotorChannelStats& stats(robot::Motor m) const { return stats_[robot::index(m)]; }
  std::uint64_t unknown_frames() const { return unknown_frames_; }
  const PositionTrackerState& position_tracker(robot::Motor m) const {
    return trackers_[robot::index(m)];
  }

 private:
  int motor_of(const CanFrame& reply) const noexcept;  // -1 when not one of ours
  void store(std::size_t i, const MotorReply& r, std::int64_t stamp,
             robot::MotorReading& out) noexcept;
  // Sends `frame` to motor i and waits for its reply; true when it came.
  bool exchange(std::size_t i, const CanFrame& frame, std::int64_t timeout_ns,
                MotorReply& reply) noexcept;
  void drain(std::int64_t now_mono_ns) noexcept;

  CanBus& bus_;
  MotorManagerConfig config_;
  std::int64_t reply_deadline_ns_;
  bool enabled_ = false;
  std::array<MotorChannelStats, robot::kMotorCount> stats_{};
  std::array<std::uint32_t, robot::kMotorCount> latched_faults_{};
  std::array<PositionTrackerState, robot::kMotorCount> trackers_{};
  std::uint64_t unknown_frames_ = 0;
};

}  // namespace satyrr::robot_io
