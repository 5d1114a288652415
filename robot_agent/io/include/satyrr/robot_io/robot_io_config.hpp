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
#include <string>

#include "satyrr/common/config_reader.hpp"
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

struct RobotIoConfig {
  DeviceBackend motors_backend = DeviceBackend::kReal;
  MotorManagerConfig motors;
  ImuConfig imu;
};

MotorRanges parse_motor_ranges(config::ConfigSection s);
RobotIoConfig parse_robot_io_config(config::ConfigSection s);

}  // namespace satyrr::robot_io
