#include "satyrr/robot_sim_io/virtual_can_bus.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

namespace satyrr::robot_sim_io {

using robot_io::CanFrame;
using robot_io::CanIoStatus;
using robot_io::SimMiniCheetahFirmware;

namespace {

SimMiniCheetahFirmware firmware_for(const robot_io::MotorManagerConfig& m, std::size_t i,
                                    double timeout_s) {
  const auto& ch = m.motors[i];
  if (ch.can_id == 0 || ch.can_id > 0xFF) {
    throw std::invalid_argument("virtual CAN bus: motor " + ch.name + " needs a CAN id 1..255");
  }
  return SimMiniCheetahFirmware(static_cast<std::uint8_t>(ch.can_id), m.master_id, ch.ranges,
                                timeout_s);
}

std::array<SimMiniCheetahFirmware, robot::kMotorCount> make_firmware(
    const robot_io::MotorManagerConfig& m, double timeout_s) {
  return {firmware_for(m, 0, timeout_s), firmware_for(m, 1, timeout_s),
          firmware_for(m, 2, timeout_s), firmware_for(m, 3, timeout_s)};
}

}  // namespace

VirtualCanBus::VirtualCanBus(robot_io::JointPhysics& joints, const SimClock& clock,
                             const robot_io::MotorManagerConfig& motors, const SimBusConfig& config)
    : joints_(joints),
      clock_(clock),
      master_id_(motors.master_id),
      firmware_(make_firmware(motors, config.firmware_timeout_s)),
      latency_ns_(static_cast<std::int64_t>(std::llround(config.latency_s * 1e9))),
      drop_probability_(config.drop_probability),
      rng_(config.seed) {
  if (!(config.drop_probability >= 0.0 && config.drop_probability < 1.0)) {
    throw std::invalid_argument("virtual CAN bus: drop_probability must be in [0, 1), got " +
                                std::to_string(config.drop_probability));
  }
  if (!(config.latency_s >= 0.0))
    throw std::invalid_argument("virtual CAN bus: latency_s must be >= 0");
}

bool VirtualCanBus::dropped() noexcept {
  return drop_probability_ > 0.0 && uniform_(rng_) < drop_probability_;
}

bool VirtualCanBus::push(const InFlight& e) noexcept {
  if (count_ == kCapacity) {
    ++stats_.queue_full;
    return false;
  }
  queue_[count_] = e;
  queue_[count_].order = next_order_++;
  ++count_;
  return true;
}

int VirtualCanBus::earliest() const noexcept {
  int best = -1;
  for (std::size_t k = 0; k < count_; ++k) {
    if (best < 0) {
      best = static_cast<int>(k);
      continue;
    }
    const InFlight& b = queue_[static_cast<std::size_t>(best)];
    const InFlight& e = queue_[k];
    if (e.due_ns < b.due_ns || (e.due_ns == b.due_ns && e.order < b.order))
      best = static_cast<int>(k);
  }
  return best;
}

CanIoStatus VirtualCanBus::send(const CanFrame& frame) noexcept {
  ++stats_.frames_sent;
  int motor = -1;
  for (std::size_t i = 0; i < robot::kMotorCount; ++i) {
    if (firmware_[i].can_id() == frame.id) motor = static_cast<int>(i);
  }
  if (motor < 0) {
    ++stats_.unaddressed_frames;
    return CanIoStatus::kOk;  // on the wire, nobody listens
  }
  auto& s = stats_.motors[static_cast<std::size_t>(motor)];
  ++s.commands_sent;
  if (dropped()) {
    ++s.commands_dropped;
    return CanIoStatus::kOk;  // the sender cannot tell
  }
  InFlight e;
  e.due_ns = clock_.now_mono_ns() + latency_ns_;
  e.frame = frame;
  e.frame.stamp_mono_ns = 0;
  e.motor = motor;
  if (!push(e)) {
    faults_ |= robot::kBusFaultTxFailed;
    return CanIoStatus::kError;
  }
  return CanIoStatus::kOk;
}

void VirtualCanBus::deliver_to_firmware(const InFlight& e) noexcept {
  const auto i = static_cast<std::size_t>(e.motor);
  auto& s = stats_.motors[i];
  if (silent_[i]) {
    ++s.commands_unheard;
    return;
  }
  const robot_io::JointStates joints = joints_.read();
  CanFrame reply;
  if (!firmware_[i].on_frame(e.frame, e.due_ns, joints[i], reply)) return;
  ++s.replies_sent;
  if (dropped()) {
    ++s.replies_dropped;
    return;
  }
  InFlight r;
  r.due_ns = e.due_ns + latency_ns_;
  r.frame = reply;
  r.frame.stamp_mono_ns = r.due_ns;
  r.motor = e.motor;
  r.to_master = true;
  if (!push(r)) faults_ |= robot::kBusFaultTxFailed;
}

void VirtualCanBus::apply_torques(std::int64_t now_mono_ns) noexcept {
  const robot_io::JointStates joints = joints_.read();
  std::array<double, robot::kMotorCount> tau{};
  for (std::size_t i = 0; i < robot::kMotorCount; ++i)
    tau[i] = firmware_[i].torque_nm(joints[i], now_mono_ns);
  joints_.apply_torques(tau, 0.0);
}

CanIoStatus VirtualCanBus::receive(CanFrame& frame, std::int64_t deadline_mono_ns) noexcept {
  bool firmware_changed = false;
  CanIoStatus status = CanIoStatus::kTimeout;
  for (int k = earliest(); k >= 0; k = earliest()) {
    const auto ku = static_cast<std::size_t>(k);
    if (queue_[ku].due_ns > deadline_mono_ns) break;
    const InFlight e = queue_[ku];
    queue_[ku] = queue_[--count_];  // order is kept by `order`, not by position
    if (!e.to_master) {
      deliver_to_firmware(e);
      firmware_changed = true;
      continue;
    }
    frame = e.frame;
    ++stats_.frames_delivered;
    ++stats_.motors[static_cast<std::size_t>(e.motor)].replies_delivered;
    status = CanIoStatus::kOk;
    break;
  }
  if (firmware_changed) apply_torques(clock_.now_mono_ns());
  return status;
}

void VirtualCanBus::service(std::int64_t now_mono_ns) noexcept {
  // Deliver the due command frames in time order; replies stay queued for the master.
  for (;;) {
    int best = -1;
    for (std::size_t j = 0; j < count_; ++j) {
      const InFlight& e = queue_[j];
      if (e.to_master || e.due_ns > now_mono_ns) continue;
      const InFlight* b = best < 0 ? nullptr : &queue_[static_cast<std::size_t>(best)];
      if (!b || e.due_ns < b->due_ns || (e.due_ns == b->due_ns && e.order < b->order))
        best = static_cast<int>(j);
    }
    if (best < 0) break;
    const auto b = static_cast<std::size_t>(best);
    const InFlight e = queue_[b];
    queue_[b] = queue_[--count_];
    deliver_to_firmware(e);
  }
  apply_torques(now_mono_ns);
}

}  // namespace satyrr::robot_sim_io
