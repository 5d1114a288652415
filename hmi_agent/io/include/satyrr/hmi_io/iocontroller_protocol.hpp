#pragma once
// I/O-controller <-> hmi_agent UDP protocol, version 1 (see IOCONTROLLER_PROTOCOL.md).
// Pure codec: fixed-size little-endian datagrams, CRC-32 (IEEE 802.3, as zlib's crc32).
#include <array>
#include <cstddef>
#include <cstdint>
#include <span>

namespace satyrr::hmi_io {

inline constexpr std::array<std::uint8_t, 4> kIoMagic{'S', 'H', 'I', 'O'};
inline constexpr std::uint8_t kIoVersion = 1;
inline constexpr std::uint8_t kTypeSensor = 1;
inline constexpr std::uint8_t kTypeCommand = 2;
inline constexpr std::size_t kSensorFrameSize = 60;
inline constexpr std::size_t kCommandFrameSize = 36;
inline constexpr std::uint8_t kCellUnitVolt = 1;

// Sensor status flags.
inline constexpr std::uint8_t kStatusCellsOk = 0x01;
inline constexpr std::uint8_t kStatusActuatorsOk = 0x02;
inline constexpr std::uint8_t kStatusDrivesEnabled = 0x04;
inline constexpr std::uint8_t kStatusDriveFault = 0x08;
// Command flags.
inline constexpr std::uint8_t kCommandEnableDrives = 0x01;

struct SensorFrame {
  std::uint8_t cell_unit = kCellUnitVolt;
  std::uint8_t status = 0;
  std::uint32_t seq = 0;
  std::int64_t sample_stamp_ns = 0;  // I/O controller's clock
  std::uint32_t echo_command_seq = 0;
  std::array<float, 6> load_cell{};
  std::array<float, 2> actuator_length_m{};
};

struct CommandFrame {
  std::uint8_t flags = 0;
  std::uint32_t seq = 0;
  std::int64_t send_stamp_ns = 0;  // hmi_agent's CLOCK_MONOTONIC
  std::uint32_t echo_sensor_seq = 0;
  std::array<float, 2> force_n{};
};

enum class DecodeStatus { kOk, kWrongSize, kBadMagic, kBadVersion, kBadType, kBadCrc, kBadUnit };

std::uint32_t crc32_ieee(std::span<const std::uint8_t> bytes) noexcept;

void encode_sensor(const SensorFrame& f, std::array<std::uint8_t, kSensorFrameSize>& out) noexcept;
DecodeStatus decode_sensor(std::span<const std::uint8_t> in, SensorFrame& f) noexcept;
void encode_command(const CommandFrame& f,
                    std::array<std::uint8_t, kCommandFrameSize>& out) noexcept;
DecodeStatus decode_command(std::span<const std::uint8_t> in, CommandFrame& f) noexcept;

const char* to_string(DecodeStatus s) noexcept;

}  // namespace satyrr::hmi_io
