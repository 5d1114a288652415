#pragma once
// Device interface (the HMI's devices room: interfaces only, as robot_agent/devices): the HMI
// hardware behind one interface: read the newest raw sample (six load cells, two
// actuator lengths), write the two actuator force commands. Non-blocking, no allocation,
// status codes (the loop never throws). Backends: IoControllerClient (UDP to the lab's
// I/O controller) and SimHmiDevice (the simulated pilot), chosen by config.
#include <cstdint>

#include "satyrr/hmi/hmi_pipeline.hpp"
#include "satyrr/hmi/operator_view.hpp"

namespace satyrr::hmi {

enum class DeviceStatus {
  kOk,       // a new sample was returned
  kNoData,   // nothing new since the last read (the sample is left unchanged)
  kStale,    // the newest sample is older than the device's max age
  kFault,    // the device reports a fault (sample.valid = false)
  kIoError,  // socket / OS error
};

struct DeviceCounters {
  std::uint64_t received = 0, lost = 0, late = 0, corrupted = 0, sent = 0, send_errors = 0;
  // Sequence numbers neither new nor late (a rebooted sender before its silence, garbage),
  // and new stream epochs accepted after a silence (IOCONTROLLER_PROTOCOL.md).
  std::uint64_t rejected = 0, epochs = 0;
};

class HmiDevice {
 public:
  virtual ~HmiDevice() = default;
  virtual DeviceStatus read(HmiRawSample& sample, std::int64_t now_mono_ns) noexcept = 0;
  virtual DeviceStatus write(const std::array<double, 2>& force_n, bool enable_drives,
                             std::int64_t now_mono_ns) noexcept = 0;
  virtual DeviceCounters counters() const noexcept = 0;
  // What the operator sees of the robot, before each read(). The hardware ignores it; a
  // simulated operator acts on it (hmi_agent's SimulatedOperatorDevice).
  virtual void observe(const OperatorView& /*view*/) noexcept {}
};

}  // namespace satyrr::hmi
