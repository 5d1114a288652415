#pragma once
// Device interface (the HMI's devices room): the joystick, the alternative input. poll()
// drains what the device has and returns the newest state; never blocks, allocates or
// throws. Backend: hmi_io::JoystickDevice (the Linux joystick API), chosen by config.
#include "satyrr/hmi/hmi_pipeline.hpp"

namespace satyrr::hmi {

class JoystickInput {
 public:
  virtual ~JoystickInput() = default;
  virtual JoystickState poll() noexcept = 0;
  virtual bool connected() const noexcept = 0;
};

}  // namespace satyrr::hmi
