#include "satyrr/hmi_io/iocontroller_protocol.hpp"

#include <bit>
#include <cstring>

namespace satyrr::hmi_io {
namespace {

static_assert(std::endian::native == std::endian::little, "codec written for little-endian hosts");

template <typename T>
void put(std::uint8_t* p, T v) noexcept {
  std::memcpy(p, &v, sizeof(T));
}
template <typename T>
T get(const std::uint8_t* p) noexcept {
  T v;
  std::memcpy(&v, p, sizeof(T));
  return v;
}

void put_header(std::uint8_t* p, std::uint8_t type, std::uint8_t b6, std::uint8_t b7) noexcept {
  std::memcpy(p, kIoMagic.data(), 4);
  p[4] = kIoVersion;
  p[5] = type;
  p[6] = b6;
  p[7] = b7;
}

DecodeStatus check_header(std::span<const std::uint8_t> in, std::size_t size,
                          std::uint8_t type) noexcept {
  if (in.size() >= 5 && std::memcmp(in.data(), kIoMagic.data(), 4) == 0 && in[4] != kIoVersion)
    return DecodeStatus::kBadVersion;
  if (in.size() != size) return DecodeStatus::kWrongSize;
  if (std::memcmp(in.data(), kIoMagic.data(), 4) != 0) return DecodeStatus::kBadMagic;
  if (in[5] != type) return DecodeStatus::kBadType;
  if (crc32_ieee(in.first(size - 4)) != get<std::uint32_t>(in.data() + size - 4))
    return DecodeStatus::kBadCrc;
  return DecodeStatus::kOk;
}

}  // namespace

std::uint32_t crc32_ieee(std::span<const std::uint8_t> bytes) noexcept {
  std::uint32_t crc = 0xFFFFFFFFu;
  for (std::uint8_t b : bytes) {
    crc ^= b;
    for (int k = 0; k < 8; ++k) crc = (crc >> 1) ^ (0xEDB88320u & (0u - (crc & 1u)));
  }
  return crc ^ 0xFFFFFFFFu;
}

void encode_sensor(const SensorFrame& f, std::array<std::uint8_t, kSensorFrameSize>& out) noexcept {
  std::uint8_t* p = out.data();
  put_header(p, kTypeSensor, f.cell_unit, f.status);
  put(p + 8, f.seq);
  put(p + 12, f.sample_stamp_ns);
  put(p + 20, f.echo_command_seq);
  for (std::size_t i = 0; i < 6; ++i) put(p + 24 + 4 * i, f.load_cell[i]);
  for (std::size_t i = 0; i < 2; ++i) put(p + 48 + 4 * i, f.actuator_length_m[i]);
  put(p + 56, crc32_ieee(std::span<const std::uint8_t>(p, 56)));
}

DecodeStatus decode_sensor(std::span<const std::uint8_t> in, SensorFrame& f) noexcept {
  const DecodeStatus s = check_header(in, kSensorFrameSize, kTypeSensor);
  if (s != DecodeStatus::kOk) return s;
  const std::uint8_t* p = in.data();
  if (p[6] != kCellUnitVolt) return DecodeStatus::kBadUnit;
  f.cell_unit = p[6];
  f.status = p[7];
  f.seq = get<std::uint32_t>(p + 8);
  f.sample_stamp_ns = get<std::int64_t>(p + 12);
  f.echo_command_seq = get<std::uint32_t>(p + 20);
  for (std::size_t i = 0; i < 6; ++i) f.load_cell[i] = get<float>(p + 24 + 4 * i);
  for (std::size_t i = 0; i < 2; ++i) f.actuator_length_m[i] = get<float>(p + 48 + 4 * i);
  return DecodeStatus::kOk;
}

void encode_command(const CommandFrame& f,
                    std::array<std::uint8_t, kCommandFrameSize>& out) noexcept {
  std::uint8_t* p = out.data();
  put_header(p, kTypeCommand, f.flags, 0);
  put(p + 8, f.seq);
  put(p + 12, f.send_stamp_ns);
  put(p + 20, f.echo_sensor_seq);
  put(p + 24, f.force_n[0]);
  put(p + 28, f.force_n[1]);
  put(p + 32, crc32_ieee(std::span<const std::uint8_t>(p, 32)));
}

DecodeStatus decode_command(std::span<const std::uint8_t> in, CommandFrame& f) noexcept {
  const DecodeStatus s = check_header(in, kCommandFrameSize, kTypeCommand);
  if (s != DecodeStatus::kOk) return s;
  const std::uint8_t* p = in.data();
  f.flags = p[6];
  f.seq = get<std::uint32_t>(p + 8);
  f.send_stamp_ns = get<std::int64_t>(p + 12);
  f.echo_sensor_seq = get<std::uint32_t>(p + 20);
  f.force_n = {get<float>(p + 24), get<float>(p + 28)};
  return DecodeStatus::kOk;
}

const char* to_string(DecodeStatus s) noexcept {
  switch (s) {
    case DecodeStatus::kOk:
      return "ok";
    case DecodeStatus::kWrongSize:
      return "wrong size";
    case DecodeStatus::kBadMagic:
      return "bad magic";
    case DecodeStatus::kBadVersion:
      return "unsupported version";
    case DecodeStatus::kBadType:
      return "wrong type";
    case DecodeStatus::kBadCrc:
      return "CRC mismatch";
    case DecodeStatus::kBadUnit:
      return "unknown unit";
  }
  return "?";
}

}  // namespace satyrr::hmi_io
