#pragma once
// The simulated operator who drives to a mark, as an HmiDevice: it wraps the simulated HMI
// hardware (SimHmiDevice) and, from the operator's view of the robot it is given before each
// read, sets the simulated pilot body's lean target (operator_model.hpp). Reads, writes and
// counters are the wrapped device's: the body's lag, the raw sensors and the pipeline then
// run exactly as with a human.
#include <memory>

#include "satyrr/hmi_io/sim_hmi_device.hpp"
#include "satyrr/hmi_sim/operator_model.hpp"

namespace satyrr::hmi_io {

class SimulatedOperatorDevice final : public hmi::HmiDevice {
 public:
  SimulatedOperatorDevice(std::unique_ptr<SimHmiDevice> device,
                          const hmi_sim::OperatorGoalConfig& goal, const hmi::PilotProfile& pilot);

  void observe(const hmi::OperatorView& view) noexcept override;
  hmi::DeviceStatus read(hmi::HmiRawSample& sample, std::int64_t now_mono_ns) noexcept override {
    return device_->read(sample, now_mono_ns);
  }
  hmi::DeviceStatus write(const std::array<double, 2>& force_n, bool enable_drives,
                          std::int64_t now_mono_ns) noexcept override {
    return device_->write(force_n, enable_drives, now_mono_ns);
  }
  hmi::DeviceCounters counters() const noexcept override { return device_->counters(); }

 private:
  std::unique_ptr<SimHmiDevice> device_;
  hmi_sim::OperatorGoalConfig goal_;
  hmi::PilotProfile pilot_;
};

}  // namespace satyrr::hmi_io
