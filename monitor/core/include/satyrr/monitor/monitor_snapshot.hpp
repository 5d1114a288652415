#pragma once
// What the web monitor shows at one instant: plain values decoded from the project's topics
// by the monitor's DDS edge (monitor/app), enum and fault names already resolved there. No
// IDL types here, so the JSON of a snapshot is testable without DDS.
#include <cstdint>
#include <string>
#include <vector>

namespace satyrr::monitor {

// Freshness of one stream as the monitor sees it: received at all, and how long ago.
struct StreamAge {
  bool received = false;
  std::uint64_t samples = 0;  // samples taken since the monitor started
  double age_s = 0.0;         // now - newest reception (monitor's monotonic clock)
};

struct RobotView {
  StreamAge stream;
  std::uint64_t session_id = 0;
  std::uint32_t seq = 0;
  std::string safety_state;   // "TELEOPERATED", ... (common/msg_names)
  std::string safety_reason;  // "armed", ...
  bool motors_damped = false;
  std::uint64_t controller_session_id = 0;
  bool balance_valid = false;
  double pitch_rad = 0.0;
  double pitch_rate_radps = 0.0;
  double position_m = 0.0;
  double velocity_mps = 0.0;
  double velocity_des_mps = 0.0;
  double yaw_rad = 0.0;
  double yaw_rate_radps = 0.0;
  double height_m = 0.0;
  double wheel_torque_nm[2] = {0.0, 0.0};
  double hip_torque_nm[2] = {0.0, 0.0};
  std::uint32_t device_fault_flags = 0;
  std::vector<std::string> device_faults;  // one name per set bit, lowest first
  std::uint32_t loop_overruns = 0;
  std::uint32_t cmd_received_count = 0;
};

struct CommandView {
  StreamAge stream;
  std::uint64_t session_id = 0;
  std::uint32_t seq = 0;
  std::string mode;    // "stop", "velocity", "acceleration"
  std::string source;  // "torso", "force_plate", "joystick", "scripted"
  double forward_velocity_mps = 0.0;
  double yaw_rate_radps = 0.0;
  double tilt_des_rad = 0.0;
  bool arm_request = false;
};

struct HmiView {
  StreamAge stream;
  double p_x_input_m = 0.0;  // the lean the mapping used
  double torso_px_m = 0.0;
  double torso_gamma_rad = 0.0;
  double theta_h_rad = 0.0;
  double actuator_force_n[2] = {0.0, 0.0};
  bool nobody_on_plate = false;
  std::string stop_reason;  // "none", "nobody_on_plate", ...
  bool link_up = false;
  bool estop = false;
};

struct LatencyView {
  bool valid = false;
  double p50_ms = 0.0;
  double p99_ms = 0.0;
  double max_ms = 0.0;
};

// One side's LinkStats: what that side measured of the stream it receives (the robot: the
// command link HMI -> robot; the HMI: the state link robot -> HMI).
struct LinkView {
  StreamAge stream;
  std::uint64_t received = 0;
  std::uint64_t lost = 0;
  double loss_percent_window = 0.0;
  double loss_percent_total = 0.0;
  std::uint32_t max_loss_run = 0;
  LatencyView one_way;
  LatencyView age_at_use;
  LatencyView rtt;
  std::string one_way_method;  // "sync", "offset", "none"
  std::uint32_t deadline_missed = 0;
  std::uint32_t liveliness_lost = 0;
};

struct MonitorSnapshot {
  double t_s = 0.0;  // since the monitor started
  RobotView robot;
  CommandView command;
  HmiView hmi;
  LinkView link_command;  // robot's LinkStats: HMI -> robot
  LinkView link_state;    // HMI's LinkStats:   robot -> HMI
  bool secure = false;
  std::uint64_t unauthenticated_participants = 0;
  std::uint64_t undecodable_samples = 0;
};

}  // namespace satyrr::monitor
