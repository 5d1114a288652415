#pragma once
// Robot hardware I/O configuration (deploy/config/robot_io.yaml): CAN bus, per-motor CAN
// ids, ranges and mapping, motor manager timing, IMU port, and the backend choice
// per device:
//   motors.backend: real (SocketCAN) | sim_can (Mini Cheetah frames on the in-process
//                   VirtualCanBus, satyrr::robot_sim_io) | sim_plant (sim::SimMotorSet)
//   imu.backend:    real (serial VN-100) | sim_packets (VN-100 binary packets into the
//                   parser, satyrr::robot_sim_io) | sim_plant (sim::SimImu)
//   (sim: the former name of sim_plant, accepted for both) parse_robot_io_config validates ranges
//   and cross-field
// consistency (unique ids, the CAN budget, reply deadline shorter than a cycle) and throws
// config::ConfigError naming file:line: key.
#include <array>
#include <cstddef>
#include <numbers>
#include <string>

#include "satyrr/common/config_fields.hpp"
#include "satyrr/common/config_reader.hpp"
#include "satyrr/common/range.hpp"
#include "satyrr/robot_io/mini_cheetah_motor_set.hpp"

namespace satyrr::robot_io {

// One enum for both devices; the parser accepts per device only its own names.
// `sim` (and kSim) is the former name of sim_plant, still accepted.
enum class DeviceBackend : std::uint8_t {
  kReal,
  kSimPlant,
  kSimCan,
  kSimPackets,
  kSim = kSimPlant
};

struct ImuConfig {
  DeviceBackend backend = DeviceBackend::kReal;
  std::string port = "/dev/ttyUSB0";
  int baud = 921600;  // VN-100 default 115200; 921600 leaves room for 200 Hz + more fields
  double stale_after_s = 0.02;  // 4 samples at 200 Hz: degraded
  double fault_after_s = 0.1;   // no sample for 20 periods: fault
  double pitch_sign = 1.0;      // mounting: robot pitch = sign * VN pitch
  int pitch_rate_axis = 1;      // 0 x, 1 y, 2 z of the sensor angular rate
  double pitch_rate_sign = 1.0;
  // Plausibility of each packet (vn100_sample_check.hpp): physical bounds, and how many
  // packets in a row may carry a TimeStartup that did not advance before they are refused.
  double max_angle_rad = 3.14159265358979323846;  // |yaw|, |pitch|, |roll|
  double max_rate_radps = 35.0;                   // per axis; the VN-100 gyro range is 2000 deg/s
  double max_accel_mps2 = 160.0;      // per axis; the VN-100 accelerometer range is 16 g
  int frozen_time_after_samples = 4;  // 20 ms at 200 Hz, as stale_after_s
  // Sample age from the sensor's TimeStartup (sensor_clock_map.hpp): the sensor-to-host
  // offset is the minimum of (read time - TimeStartup) over this much sensor time.
  double time_offset_window_s = 2.0;
};

// The four channels, in robot::Motor order, each by name.
inline constexpr std::array<const char*, robot::kMotorCount> kMotorChannelNames = {
    "hip_left", "hip_right", "wheel_left", "wheel_right"};

// A MotorManagerConfig whose channels are named in order with CAN ids 1 ... 4.
inline MotorManagerConfig default_motor_manager_config() {
  MotorManagerConfig m;
  for (std::size_t i = 0; i < robot::kMotorCount; ++i) {
    m.motors[i].name = kMotorChannelNames[i];
    m.motors[i].can_id = static_cast<std::uint32_t>(i + 1);
  }
  return m;
}

struct RobotIoConfig {
  DeviceBackend motors_backend = DeviceBackend::kReal;
  MotorManagerConfig motors = default_motor_manager_config();
  ImuConfig imu;
};

// The field tables of robot_io.yaml (satyrr/common/config_fields.hpp): each key once; the
// member initialisers are the defaults. Each device accepts only its own backend names.
inline constexpr fields::Named<DeviceBackend> kMotorBackendNames[] = {
    {"real", DeviceBackend::kReal},
    {"sim_can", DeviceBackend::kSimCan},
    {"sim_plant", DeviceBackend::kSimPlant},
    {"sim", DeviceBackend::kSimPlant}};
inline constexpr fields::Named<DeviceBackend> kImuBackendNames[] = {
    {"real", DeviceBackend::kReal},
    {"sim_packets", DeviceBackend::kSimPackets},
    {"sim_plant", DeviceBackend::kSimPlant},
    {"sim", DeviceBackend::kSimPlant}};
inline constexpr fields::Named<PositionBeyondRange> kPositionBeyondNames[] = {
    {"wrap", PositionBeyondRange::kWrap}, {"saturate", PositionBeyondRange::kSaturate}};
inline constexpr fields::Named<int> kRateAxisNames[] = {{"x", 0}, {"y", 1}, {"z", 2}};

template <class V, fields::Of<MotorRanges> C>
void visit_fields(V& v, C& c) {
  v.number("position_max_rad", c.position_max_rad, Range::positive(), "P in [-max, +max]");
  v.choice("position_beyond_max", c.position_beyond_max, kPositionBeyondNames,
           "the firmware's reply beyond the range (stock firmware: wrap)");
  v.number("velocity_max_radps", c.velocity_max_radps, Range::positive(), "V in [-max, +max]");
  v.number("kp_max_nm_per_rad", c.kp_max_nm_per_rad, Range::positive(), "KP in [0, max]");
  v.number("kd_max_nm_s_per_rad", c.kd_max_nm_s_per_rad, Range::positive(), "KD in [0, max]");
  v.number("torque_max_nm", c.torque_max_nm, Range::positive(), "T in [-max, +max]");
}

template <class V, fields::Of<ImuConfig> C>
void visit_fields(V& v, C& c) {
  v.choice("backend", c.backend, kImuBackendNames,
           "real: serial VN-100; sim_packets: VN-100 packets into the parser; sim_plant: "
           "sim::SimImu (sim: its former name)");
  v.string("port", c.port, "the VN-100's serial port");
  v.integer("baud", c.baud, 9600, 921600,
            "a VN-100 baud rate; 921600 leaves room for 200 Hz + more fields");
  v.number("stale_after_s", c.stale_after_s, Range::positive(), "no sample this long: degraded");
  v.number("fault_after_s", c.fault_after_s, Range::positive(), "no sample this long: fault");
  v.number("pitch_sign", c.pitch_sign, Range::any(), "mounting: robot pitch = sign * VN pitch");
  v.choice("pitch_rate_axis", c.pitch_rate_axis, kRateAxisNames,
           "the sensor angular rate's axis that is the pitch rate");
  v.number("pitch_rate_sign", c.pitch_rate_sign, Range::any(), "its sign (1 or -1)");
  v.number("max_angle_rad", c.max_angle_rad, Range{0.0, std::numbers::pi, false, true},
           "plausibility: |yaw|, |pitch|, |roll|");
  v.number("max_rate_radps", c.max_rate_radps, Range{0.0, 100.0, false, true},
           "plausibility, per axis (the VN-100 gyro range is 2000 deg/s)");
  v.number("max_accel_mps2", c.max_accel_mps2, Range{0.0, 1000.0, false, true},
           "plausibility, per axis (the VN-100 accelerometer range is 16 g)");
  v.integer("frozen_time_after_samples", c.frozen_time_after_samples, 1, 1000,
            "packets in a row whose TimeStartup did not advance before they are refused");
  v.number("time_offset_window_s", c.time_offset_window_s, Range::closed(0.1, 60.0),
           "the sensor-to-host offset is the minimum over this much sensor time");
}

template <class V, fields::Of<RobotIoConfig> C>
void visit_fields(V& v, C& c) {
  v.group("can", "the CAN bus", [&c](auto& g) {
    g.string("interface", c.motors.bus_name, "SocketCAN interface");
    g.number("bitrate_bps", c.motors.bitrate_bps, Range::positive(), "the bus bit rate");
    g.integer("master_id", c.motors.master_id, 0, 0x7FF,
              "replies arrive on this id; byte 0 names the motor");
    g.number("max_utilisation", c.motors.max_bus_utilisation, Range{0.0, 1.0, false, true},
             "the CAN budget: the cycle's frames may use this share of the bus");
  });
  v.group("motors", "the motor manager", [&c](auto& g) {
    g.choice("backend", c.motors_backend, kMotorBackendNames,
             "real: SocketCAN; sim_can: Mini Cheetah frames on the virtual CAN bus; sim_plant: "
             "sim::SimMotorSet (sim: its former name)");
    g.number("cycle_rate_hz", c.motors.cycle_rate_hz, Range::positive(),
             "command/reply cycles per second");
    g.number("reply_deadline_s", c.motors.reply_deadline_s, Range::positive(),
             "a reply later than this in its cycle is late (shorter than one cycle)");
    g.integer("fault_after_missed", c.motors.fault_after_missed, 1, 3,
              "missed replies in a row: motor fault");
    g.number("enable_reply_timeout_s", c.motors.enable_reply_timeout_s, Range::positive(),
             "wait this long for a reply to enter motor mode");
    g.integer("enable_attempts", c.motors.enable_attempts, 1, 20, "tries to enter motor mode");
    g.boolean("zero_on_enable", c.motors.zero_on_enable, "set zero at enable (at standstill only)");
    g.number("zero_max_speed_radps", c.motors.zero_max_speed_radps, Range::positive(),
             "standstill for setting zero");
    g.list("channels", robot::kMotorCount,
           {"needs exactly 4 entries: hip_left, hip_right, wheel_left, wheel_right (in that "
            "order)"},
           "one per motor, in order: hip_left, hip_right, wheel_left, wheel_right",
           [&c](auto& e, std::size_t i) {
             auto& ch = c.motors.motors[i];
             e.string("name", ch.name, "the channel's name, as its place in the list");
             e.integer("can_id", ch.can_id, 1, 0xFF, "the motor's CAN id");
             e.number("direction", ch.direction, Range::any(),
                      "1 or -1: joint = direction * motor");
             e.number("offset_rad", ch.offset_rad, Range::closed(-6.3, 6.3),
                      "joint zero in motor coordinates");
             e.section("ranges", ch.ranges, "the firmware's ranges of the command and reply");
           });
  });
  v.section("imu", c.imu, "the VN-100 IMU");
}

// A VN-100 baud rate, the stale/fault/window order, signs of 1 or -1.
void check_rules(const ImuConfig& c, const fields::RuleCheck& r);
// The reply deadline within a cycle, the channels' names, distinct CAN ids other than the
// master's, directions of 1 or -1 and the CAN budget.
void check_rules(const RobotIoConfig& c, const fields::RuleCheck& r);

RobotIoConfig parse_robot_io_config(config::ConfigSection s);

}  // namespace satyrr::robot_io
