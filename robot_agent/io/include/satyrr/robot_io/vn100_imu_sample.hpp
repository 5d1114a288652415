#pragma once
// VN-100 packet -> robot::ImuSample: the one mapping every VN-100 backend uses (the serial
// port backend and the simulated packet stream of satyrr::robot_sim_io), so a simulated
// run exercises exactly the code the robot runs.
//   pitch      = pitch_sign * VN pitch (deg -> rad)
//   pitch rate = pitch_rate_sign * angular rate[pitch_rate_axis]
//   roll       = VN roll, yaw rate = angular rate z (sensor z down)
// The sample's stamp is when the sensor measured it: its TimeStartup mapped to the host
// clock by a SensorClockMap (sensor_clock_map.hpp: the minimum read-minus-sensor offset over
// imu.time_offset_window_s), so a sample read late (a stalled serial read, then a burst)
// keeps its true age in imu_status(), the estimator and the safety supervisor. A packet
// without TimeStartup is stamped with its read time.
// Pure: the read time comes in as an argument.
#include <cstdint>

#include "satyrr/robot/imu.hpp"
#include "satyrr/robot_io/robot_io_config.hpp"
#include "satyrr/robot_io/sensor_clock_map.hpp"
#include "satyrr/robot_io/vn100_packet.hpp"
#include "satyrr/robot_io/vn100_sample_check.hpp"

namespace satyrr::robot_io {

// Maps one packet to the robot's sample (increments sample_count, sets valid).
void to_imu_sample(const Vn100Packet& p, const ImuConfig& mounting, robot::ImuSample& out);
// A parsed packet as a backend receives it: ignored (false) unless it carries YawPitchRoll
// and AngularRate, and refused (false, `latest` unchanged) unless `check` accepts it
// (non-finite or out-of-range values, a TimeStartup that stopped advancing:
// vn100_sample_check.hpp); otherwise mapped and stamped with its TimeStartup through `clock`
// (or with `read_mono_ns`, when it was read, if it carries no TimeStartup).
bool accept_vn100_packet(const Vn100Packet& p, const ImuConfig& mounting, std::int64_t read_mono_ns,
                         Vn100SampleCheck& check, SensorClockMap& clock,
                         robot::ImuSample& latest) noexcept;
// Age-based status of the newest sample: kFault before any sample or after fault_after_s,
// kDegraded after stale_after_s.
robot::DeviceStatus imu_status(const robot::ImuSample& s, std::int64_t now_mono_ns,
                               const ImuConfig& c);

}  // namespace satyrr::robot_io
