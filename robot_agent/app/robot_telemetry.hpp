#pragma once
// What the robot's loop hands to its status thread each step (LatestSlot) and the safety
// transitions it logs (SpscRing): plain data, no DDS types.
#include <cstdint>

#include "satyrr/robot/safety/estop_latch.hpp"

namespace satyrr::robot {

struct RobotTelemetry {
  std::int64_t loop_time_ns = 0;  // since the loop started
  std::uint32_t safety_state = 0;
  std::uint32_t safety_reason = 0;
  std::uint32_t command_status = 0;
  bool motors_damped = true;
  bool estimate_valid = false;
  double pitch_rad = 0.0;
  double velocity_mps = 0.0;
  double velocity_des_mps = 0.0;
  double position_m = 0.0;
  double yaw_rad = 0.0;
  double max_abs_pitch_rad = 0.0;       // since start (estimate)
  double max_abs_true_pitch_rad = 0.0;  // since start (simulated plant's ground truth)
  bool fell = false;                    // the fall detector fired at least once
  bool fell_balancing = false;          // ... while the supervisor had the motors balancing
  double height_m = 0.0;                // estimated hip-to-wheel height
  std::uint32_t device_faults = 0;
  std::uint64_t controller_session_id = 0;
  std::uint64_t rejected_foreign_commands = 0;
  std::uint64_t rejected_foreign_writer = 0;   // edge + link monitor + supervisor
  std::uint64_t rejected_implausible_seq = 0;  // link monitor
  std::uint64_t rejected_operator_control =
      0;                                  // forged session_ended (edge) + refused resets (loop)
  std::uint64_t rejected_link_stats = 0;  // edge
  safety::EstopLatch latch{};
  std::uint64_t latch_version = 0;
};

struct SafetyTransition {
  std::int64_t loop_time_ns = 0;
  std::uint32_t state = 0;
  std::uint32_t reason = 0;
  double velocity_mps = 0.0;
};

}  // namespace satyrr::robot
