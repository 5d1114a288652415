#include "satyrr/hmi/loop/simulated_operator_device.hpp"

namespace satyrr::hmi {

SimulatedOperatorDevice::SimulatedOperatorDevice(std::unique_ptr<hmi_io::SimHmiDevice> device,
                                                 const OperatorGoalConfig& goal, const PilotProfile& pilot)
    : device_(std::move(device)), goal_(goal), pilot_(pilot) {}

void SimulatedOperatorDevice::observe(const OperatorView& view) noexcept {
  device_->pilot().set_target_override({operator_lean_target_m(goal_, pilot_, view), 0.0, true});
}

}  // namespace satyrr::hmi
