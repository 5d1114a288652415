#pragma once
// Identity of the DDS DataWriter that wrote a sample: its 16-byte RTPS GUID (12-byte
// participant prefix + 4-byte entity id). Plain bytes, so pure code (link monitor, safety)
// can bind a session to a writer without seeing DDS types.
#include <array>
#include <cstdint>
#include <cstring>

namespace satyrr {

struct WriterId {
  std::array<std::uint8_t, 16> guid{};

  bool valid() const noexcept {
    for (auto b : guid) {
      if (b != 0) return true;
    }
    return false;
  }
  // Same participant (first 12 bytes: the GUID prefix).
  bool same_participant(const WriterId& o) const noexcept {
    return std::memcmp(guid.data(), o.guid.data(), 12) == 0;
  }
  friend bool operator==(const WriterId& a, const WriterId& b) noexcept { return a.guid == b.guid; }
  friend bool operator!=(const WriterId& a, const WriterId& b) noexcept { return !(a == b); }
};

}  // namespace satyrr
