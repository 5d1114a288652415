#pragma once
// Simulated HMI hardware: the simulated pilot in lock-step. Every read() advances the
// pilot by one loop period and returns its raw sensor values stamped `now`; write() sets
// the actuator forces the pilot feels from the next advance on.
#include "satyrr/hmi/hmi_device.hpp"
#include "satyrr/hmi_sim/simulated_pilot.hpp"

namespace satyrr::hmi_io {

class SimHmiDevice final : public hmi::HmiDevice {
 public:
  SimHmiDevice(const satyrr::hmi::HmiConfig& config, const satyrr::hmi_sim::PilotBodyParams& body,
               satyrr::hmi_sim::PilotScript script, double period_s)
      : pilot_(config, body, std::move(script)), period_s_(period_s) {}

  hmi::DeviceStatus read(satyrr::hmi::HmiRawSample& s, std::int64_t now_mono_ns) noexcept override {
    if (started_) pilot_.advance(period_s_);
    started_ = true;
    s = pilot_.raw_sample(now_mono_ns, now_mono_ns);
    ++counters_.received;
    return hmi::DeviceStatus::kOk;
  }
  hmi::DeviceStatus write(const std::array<double, 2>& f, bool enable,
                          std::int64_t) noexcept override {
    pilot_.set_actuator_forces(enable ? f[0] : 0.0, enable ? f[1] : 0.0);
    ++counters_.sent;
    return hmi::DeviceStatus::kOk;
  }
  hmi::DeviceCounters counters() const noexcept override { return counters_; }
  satyrr::hmi_sim::SimulatedPilot& pilot() noexcept { return pilot_; }

 private:
  satyrr::hmi_sim::SimulatedPilot pilot_;
  double period_s_;
  bool started_ = false;
  hmi::DeviceCounters counters_;
};

}  // namespace satyrr::hmi_io
