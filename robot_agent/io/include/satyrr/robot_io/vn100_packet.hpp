#pragma once
// VN-100 binary output packet, Common group (group bit 0) only:
//   [0xFA][group=0x01][field mask u16 LE][payload, fields in bit order, LE][CRC16 BE]
// CRC-16/XMODEM over group..payload. Supported Common fields and payload sizes:
//   bit0 TimeStartup u64 ns (8)   bit1 TimeGps (8)      bit2 TimeSyncIn (8)
//   bit3 YawPitchRoll 3xf32 deg (12)  bit4 Quaternion (16)  bit5 AngularRate 3xf32 rad/s (12)
//   bit6 Position (24) bit7 Velocity (12) bit8 Accel (12) bit9 Imu (24) bit10 MagPres (20)
//   bit11 DeltaTheta (28) bit12 InsStatus (2) bit13 SyncInCnt (4) bit14 TimeGpsPps (8)
// Angular rate and Accel are in the sensor frame (x forward, y right, z down); YPR is 3-2-1
// Euler.
#include <array>
#include <cstddef>
#include <cstdint>

namespace satyrr::robot_io {

inline constexpr std::uint8_t kVn100Sync = 0xFA;
inline constexpr std::uint8_t kVn100GroupCommon = 0x01;
inline constexpr std::uint16_t kVn100TimeStartup = 1U << 0;
inline constexpr std::uint16_t kVn100YawPitchRoll = 1U << 3;
inline constexpr std::uint16_t kVn100AngularRate = 1U << 5;
inline constexpr std::uint16_t kVn100Accel = 1U << 8;
inline constexpr std::size_t kVn100MaxPacketBytes = 256;

struct Vn100Packet {
  std::uint16_t fields = 0;           // Common-group mask the packet carried
  std::uint64_t time_startup_ns = 0;  // sensor clock since power-up
  std::array<float, 3> yaw_pitch_roll_deg{};
  std::array<float, 3> angular_rate_radps{};  // sensor x, y, z
  std::array<float, 3> accel_mps2{};          // sensor x, y, z (compensated acceleration)
};

// Payload bytes of one Common-group field (bit 0..14); 0 for an unknown bit.
std::size_t vn100_common_field_size(int bit);
// Payload size of a Common-group mask; 0 when the mask holds an unknown bit or is empty.
std::size_t vn100_common_payload_size(std::uint16_t mask);

// Writes a complete packet (sync .. CRC) carrying `packet.fields`; fields other than
// TimeStartup, YawPitchRoll, AngularRate and Accel are written as zeros. Returns the byte count,
// 0 if `capacity` is too small or the mask is invalid.
std::size_t encode_vn100_packet(const Vn100Packet& packet, std::uint8_t* out, std::size_t capacity);

}  // namespace satyrr::robot_io
