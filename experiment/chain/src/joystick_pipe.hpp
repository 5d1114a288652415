#pragma once
// The pilot's hand on a joystick as the agent's JoystickDevice (the real parser) reads it:
// Linux joystick events (8 bytes: u32 time_ms, s16 value, u8 type, u8 number) written into a
// pipe whose read end the device owns.
#include <cstdint>

#include "satyrr/common/unique_fd.hpp"
#include "satyrr/hmi_io/joystick.hpp"

namespace satyrr::experiment {

class JoystickPipe {
 public:
  JoystickPipe();  // setup: throws std::system_error when the pipe cannot be made
  int take_read_fd() noexcept;
  // An axis event, `value` in [-1, 1] (clamped); `init`: the driver's initial-state event.
  void axis(int number, double value, bool init) noexcept;

 private:
  int read_fd_ = -1;
  UniqueFd write_;
  std::uint32_t time_ms_ = 0;
};

// The pipe and the device reading it, both axes announced at rest.
struct PipedJoystick {
  explicit PipedJoystick(const hmi_io::JoystickAxes& axes);
  // One deflection of both axes (forward, twist in [-1, 1]; the axes' inversion applied).
  void deflect(double forward, double twist) noexcept;

  JoystickPipe pipe;
  hmi_io::JoystickDevice device;
  hmi_io::JoystickAxes axes;
};

}  // namespace satyrr::experiment
