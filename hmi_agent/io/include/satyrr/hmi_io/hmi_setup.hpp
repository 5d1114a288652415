#pragma once
// Loads hmi_devices.yaml + a pilot profile into the core config and the backend choices,
// and builds the configured hmi::HmiDevice. For hmi_agent's main:
//   auto setup = load_hmi_setup(devices_path, pilot_path);
//   HmiPipeline pipeline(setup.core);
//   auto device = make_hmi_device(setup, 0.001);
//   std::optional<JoystickDevice> joy; if (setup.core.pilot.source == InputSource::kJoystick)
//   joy.emplace(setup.joystick_device, setup.joystick_axes);
#include <memory>
#include <string>

#include "satyrr/hmi/hmi_config.hpp"
#include "satyrr/hmi/hmi_device.hpp"
#include "satyrr/hmi_io/iocontroller_client.hpp"
#include "satyrr/hmi_io/joystick.hpp"
#include "satyrr/hmi_io/sim_hmi_device.hpp"
#include "satyrr/hmi_sim/balance_reflex.hpp"

namespace satyrr::hmi_io {

struct HmiSetup {
  satyrr::hmi::HmiConfig core;
  enum class Backend { kSim, kIoController } backend = Backend::kSim;
  IoControllerConfig iocontroller;
  std::string sim_script;                           // empty: stand upright
  satyrr::hmi_sim::BalanceReflexParams sim_reflex;  // backends.sim.reflex (balance_reflex.hpp)
  bool sim_pilot_active =
      true;  // backends.sim.pilot: active | passive (a torso on the spring, no human)
  std::string joystick_device = "/dev/input/js0";
  JoystickAxes joystick_axes;
};

HmiSetup load_hmi_setup(const std::string& devices_path, const std::string& pilot_path);
std::unique_ptr<hmi::HmiDevice> make_hmi_device(const HmiSetup& s, double period_s);
// The sim backend's device (the simulated pilot following s.sim_script), whatever s.backend.
std::unique_ptr<SimHmiDevice> make_sim_hmi_device(const HmiSetup& s, double period_s);

}  // namespace satyrr::hmi_io
