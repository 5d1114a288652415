#include "satyrr/hmi_io/simulated_operator_device.hpp"

namespace satyrr::hmi_io {

SimulatedOperatorDevice::SimulatedOperatorDevice(std::unique_ptr<SimHmiDevice> device,
                                                 const hmi_sim::OperatorGoalConfig& goal,
                                                 const hmi::PilotProfile& pilot)
    : device_(std::move(device)), goal_(goal), pilot_(pilot) {}

void SimulatedOperatorDevice::observe(const hmi::OperatorView& view) noexcept {
  device_->pilot().set_target_override(
      {hmi_sim::operator_lean_target_m(goal_, pilot_, view), 0.0, true});
}

}  // namespace satyrr::hmi_io
