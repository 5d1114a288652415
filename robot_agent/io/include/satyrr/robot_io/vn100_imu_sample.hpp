#pragma once
// VN-100 packet -> robot::ImuSample: the one mapping every VN-100 backend uses (the serial
// port backend and the simulated packet stream of satyrr::robot_sim_io), so a simulated
// run exercises exactly the code the robot runs.
//   pitch      = pitch_sign * VN pitch (deg -> rad)
//   pitch rate = pitch_rate_sign * angular rate[pitch_rate_axis]
//   roll       = VN roll, yaw rate = angular rate z (sensor z down)
// Pure: the stamp comes in as an argument.
#include <cstdint>

#include "satyrr/robot/imu.hpp"
#include "satyrr/robot_io/robot_io_config.hpp"
#include "satyrr/robot_io/vn100_packet.hpp"
#include "satyrr/robot_io/vn100_sample_check.hpp"

namespace satyrr::robot_io {

// Maps one packet to the robot's sample (increments sample_count, sets valid).
void to_imu_sample(const Vn100Packet& p, const ImuConfig& mounting, robot::ImuSample& out);
// A parsed packet as a backend receives it: ignored (false) unless it carries YawPitchRoll
// and AngularRate, and refused (false, `latest` unchanged) unless `check` accepts it
// (non-finite or out-of-range values, a TimeStartup that stopped advancing:
// vn100_sample_check.hpp); otherwise mapped and stamped with `stamp_mono_ns` (when it was
// read).
bool accept_vn100_packet(const Vn100Packet& p, const ImuConfig& mounting, std::int64_t stamp_mono_ns,
                         Vn100SampleCheck& check, robot::ImuSample& latest) noexcept;
// Age-based status of the newest sample: kFault before any sample or after fault_after_s,
// kDegraded after stale_after_s.
robot::DeviceStatus imu_status(const robot::ImuSample& s, std::int64_t now_mono_ns, const ImuConfig& c);

}  // namespace satyrr::robot_io
