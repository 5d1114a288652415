#pragma once
// A CAN bus as the motor manager sees it. Backends: SocketCanBus (real or vcan), the
// in-process VirtualCanBus with simulated Mini Cheetah firmware, and test fakes.
// Everything here is called inside the loop: no allocation, lock, log or throw.
#include <cstdint>

#include "satyrr/common/clock.hpp"
#include "satyrr/robot/motor_set.hpp"
#include "satyrr/robot_io/can_frame.hpp"

namespace satyrr::robot_io {

enum class CanIoStatus : std::uint8_t { kOk, kTimeout, kError };

struct CanFilter {
  std::uint32_t id = 0;
  std::uint32_t mask = 0x7FF;  // frame accepted when (frame.id & mask) == (id & mask)
};

class CanBus {
 public:
  virtual ~CanBus() = default;
  // Queues one frame for transmission without blocking. kError (and kBusFaultTxFailed
  // in bus_faults()) when the controller refuses it.
  virtual CanIoStatus send(const CanFrame& frame) noexcept = 0;
  // Waits for the next data frame until the CLOCK_MONOTONIC deadline (a deadline in the
  // past polls once). Error frames are consumed and recorded in bus_faults().
  virtual CanIoStatus receive(CanFrame& frame, std::int64_t deadline_mono_ns) noexcept = 0;
  // robot::BusFault bits seen since the last clear.
  virtual std::uint32_t bus_faults() const noexcept = 0;
  virtual void clear_bus_faults() noexcept = 0;
  // The time base receive() deadlines are in: CLOCK_MONOTONIC for real buses, simulated
  // time for the in-process VirtualCanBus. The motor manager's enable / disable exchanges
  // take their deadlines from here; cycle() uses the `now` it is given.
  virtual std::int64_t now_mono_ns() const noexcept { return mono_now_ns(); }
};

}  // namespace satyrr::robot_io
