#pragma once
// The simulated operator who drives to a mark, as an HmiDevice: it wraps the simulated HMI
// hardware (SimHmiDevice) and, from the operator's view of the robot it is given before each
// read, sets the simulated pilot body's lean target (operator_model.hpp). Reads, writes and
// counters are the wrapped device's: the body's lag, the raw sensors and the pipeline then
// run exactly as with a human.
#include <memory>

#include "satyrr/hmi/loop/operator_model.hpp"
#include "satyrr/hmi_io/sim_hmi_device.hpp"

namespace satyrr::hmi {

class SimulatedOperatorDevice final : public hmi_io::HmiDevice {
 public:
  SimulatedOperatorDevice(std::unique_ptr<hmi_io::SimHmiDevice> device, const OperatorGoalConfig& goal,
                          const PilotProfile& pilot);

  void observe(const OperatorView& view) noexcept override;
  hmi_io::DeviceStatus read(HmiRawSample& sample, std::int64_t now_mono_ns) noexcept override {
    return device_->read(sample, now_mono_ns);
  }
  hmi_io::DeviceStatus write(const std::array<double, 2>& force_n, bool enable_drives,
                             std::int64_t now_mono_ns) noexcept override {
    return device_->write(force_n, enable_drives, now_mono_ns);
  }
  hmi_io::DeviceCounters counters() const noexcept override { return device_->counters(); }

 private:
  std::unique_ptr<hmi_io::SimHmiDevice> device_;
  OperatorGoalConfig goal_;
  PilotProfile pilot_;
};

}  // namespace satyrr::hmi
