#pragma once
// Fault-injecting fake CAN bus for unit tests: behind it, four simulated Mini Cheetah
// firmwares answer immediately. A motor can be silenced, replies can be held back one
// call (late), and bus faults injected. receive() never waits: no reply means timeout.
#include <deque>
#include <set>
#include <vector>

#include "satyrr/robot_io/can_bus.hpp"
#include "satyrr/robot_io/sim_mini_cheetah_firmware.hpp"

namespace satyrr::robot_io::fakes {

class FakeCanBus final : public CanBus {
 public:
  explicit FakeCanBus(std::vector<std::uint8_t> ids, std::uint32_t master = 0) {
    for (auto id : ids) firmware.emplace_back(id, master, MotorRanges{}, 0.0);
  }
  CanIoStatus send(const CanFrame& f) noexcept override {
    sent.push_back(f);
    if (fail_send) {
      faults_ |= robot::kBusFaultTxFailed;
      return CanIoStatus::kError;
    }
    for (std::size_t i = 0; i < firmware.size(); ++i) {
      CanFrame reply;
      if (firmware[i].on_frame(f, 0, joints[i], reply) && !silent.count(firmware[i].can_id())) {
        (delay_next.count(firmware[i].can_id()) ? held : queue).push_back(reply);
        delay_next.erase(firmware[i].can_id());
      }
    }
    return CanIoStatus::kOk;
  }
  CanIoStatus receive(CanFrame& f, std::int64_t) noexcept override {
    if (queue.empty()) {
      // what was held back arrives after this deadline expired
      for (auto& h : held) queue.push_back(h);
      held.clear();
      return CanIoStatus::kTimeout;
    }
    f = queue.front();
    queue.pop_front();
    return CanIoStatus::kOk;
  }
  std::uint32_t bus_faults() const noexcept override { return faults_; }
  void clear_bus_faults() noexcept override { faults_ = 0; }
  void inject(std::uint32_t fault) { faults_ |= fault; }

  std::vector<SimMiniCheetahFirmware> firmware;
  std::array<JointState, 4> joints{};
  std::vector<CanFrame> sent;
  std::deque<CanFrame> queue, held;
  std::set<std::uint8_t> silent, delay_next;
  bool fail_send = false;

 private:
  std::uint32_t faults_ = 0;
};

}  // namespace satyrr::robot_io::fakes
