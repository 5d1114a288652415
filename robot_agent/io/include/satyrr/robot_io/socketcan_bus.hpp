#pragma once
// SocketCAN raw socket bound to one interface (can0 on the robot, vcan0 in tests).
// Non-blocking socket; receive() waits with ppoll until a deadline. Error frames
// (controller error-passive, bus-off, tx timeout) are subscribed to and turned into
// robot::BusFault bits. Reception stamps are the kernel's (SO_TIMESTAMPNS, realtime)
// converted to CLOCK_MONOTONIC.
// Construction throws std::runtime_error naming the interface and the errno text; a
// kernel without AF_CAN gives SocketCanUnavailable (tests skip on it outside the guest).
#include <cstdint>
#include <span>
#include <stdexcept>
#include <string>

#include "satyrr/common/unique_fd.hpp"
#include "satyrr/robot_io/can_bus.hpp"

namespace satyrr::robot_io {

class SocketCanUnavailable : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

struct SocketCanStats {
  std::uint64_t frames_sent = 0;
  std::uint64_t frames_received = 0;
  std::uint64_t error_frames = 0;
  std::uint64_t send_failures = 0;
};

class SocketCanBus final : public CanBus {
 public:
  // Empty `filters` receives every data frame.
  explicit SocketCanBus(const std::string& interface, std::span<const CanFilter> filters = {});

  CanIoStatus send(const CanFrame& frame) noexcept override;
  CanIoStatus receive(CanFrame& frame, std::int64_t deadline_mono_ns) noexcept override;
  std::uint32_t bus_faults() const noexcept override { return faults_; }
  void clear_bus_faults() noexcept override { faults_ = 0; }

  const SocketCanStats& stats() const { return stats_; }
  const std::string& interface() const { return interface_; }

 private:
  // One non-blocking read; kTimeout when nothing is queued.
  CanIoStatus read_one(CanFrame& frame, bool& was_error) noexcept;

  std::string interface_;
  UniqueFd fd_;
  std::uint32_t faults_ = 0;
  SocketCanStats stats_;
};

// Maps a SocketCAN error frame (can_id with CAN_ERR_FLAG, data[1] controller status) to
// robot::BusFault bits. Pure; exposed for tests.
std::uint32_t bus_faults_from_error_frame(std::uint32_t can_id, const std::uint8_t* data,
                                          std::uint8_t dlc);

}  // namespace satyrr::robot_io
