#pragma once
// Joystick through the Linux joystick interface (/dev/input/jsN, <linux/joystick.h>):
// 8-byte events { u32 time_ms; s16 value; u8 type; u8 number } in host byte order, type
// JS_EVENT_BUTTON 0x01, JS_EVENT_AXIS 0x02, | JS_EVENT_INIT 0x80 for the initial state
// the driver sends on open. Axis values -32767..32767 are normalised to -1..1.
// JoystickParser is pure (bytes in, state out; a partial event waits for its remaining
// bytes). JoystickDevice reads the device non-blocking; a read error (ENODEV after an
// unplug) or end of file marks it disconnected, which the pipeline turns into a stop.
#include <array>
#include <cstdint>
#include <span>
#include <string>

#include "satyrr/common/unique_fd.hpp"
#include "satyrr/hmi/hmi_pipeline.hpp"
#include "satyrr/hmi/joystick_input.hpp"

namespace satyrr::hmi_io {

struct JoystickAxes {
  int axis_px = 1;
  int axis_gamma = 0;
  bool invert_px = true;
  bool invert_gamma = true;
};

class JoystickParser {
 public:
  static constexpr int kMaxAxes = 16;
  static constexpr int kMaxButtons = 32;
  // Returns the number of complete events consumed.
  int feed(std::span<const std::uint8_t> bytes) noexcept;
  double axis(int n) const noexcept {
    return n >= 0 && n < kMaxAxes ? axes_[static_cast<std::size_t>(n)] : 0.0;
  }
  bool button(int n) const noexcept {
    return n >= 0 && n < kMaxButtons && buttons_[static_cast<std::size_t>(n)];
  }
  bool initialised() const noexcept { return init_seen_; }
  std::uint32_t last_time_ms() const noexcept { return last_time_ms_; }

 private:
  std::array<double, kMaxAxes> axes_{};
  std::array<bool, kMaxButtons> buttons_{};
  std::array<std::uint8_t, 8> partial_{};
  std::size_t partial_len_ = 0;
  bool init_seen_ = false;
  std::uint32_t last_time_ms_ = 0;
  void apply(const std::uint8_t* e) noexcept;
};

satyrr::hmi::JoystickState joystick_state(const JoystickParser& p, const JoystickAxes& axes,
                                          bool connected) noexcept;

class JoystickDevice final : public satyrr::hmi::JoystickInput {
 public:
  // Opens the device (O_RDONLY | O_NONBLOCK); throws std::system_error naming it on failure.
  JoystickDevice(const std::string& path, const JoystickAxes& axes);
  // Takes ownership of an already open, non-blocking descriptor (tests: a pipe).
  JoystickDevice(int fd, const JoystickAxes& axes);

  // Drains pending events; never blocks.
  satyrr::hmi::JoystickState poll() noexcept override;
  bool connected() const noexcept override { return fd_.valid(); }

 private:
  UniqueFd fd_;
  JoystickAxes axes_;
  JoystickParser parser_;
};

}  // namespace satyrr::hmi_io
