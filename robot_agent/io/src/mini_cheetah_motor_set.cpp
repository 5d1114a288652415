#include "satyrr/robot_io/mini_cheetah_motor_set.hpp"

#include <cmath>
#include <stdexcept>

#include "satyrr/robot_io/can_budget.hpp"

namespace satyrr::robot_io {

using robot::DeviceStatus;
using robot::kMotorCount;

namespace {
std::string hex_id(std::uint32_t id) {
  char b[16];
  std::snprintf(b, sizeof b, "0x%02X", id);
  return b;
}
std::int64_t to_ns_i(double s) { return static_cast<std::int64_t>(std::llround(s * 1e9)); }
}  // namespace

MiniCheetahMotorSet::MiniCheetahMotorSet(CanBus& bus, const MotorManagerConfig& config)
    : bus_(bus), config_(config), reply_deadline_ns_(to_ns_i(config.reply_deadline_s)) {
  if (config_.fault_after_missed < 1 || config_.fault_after_missed > 3) {
    throw std::invalid_argument("motor manager: fault_after_missed must be 1..3");
  }
  if (!(config_.reply_deadline_s > 0.0) ||
      config_.reply_deadline_s * config_.cycle_rate_hz >= 1.0) {
    throw std::invalid_argument(
        "motor manager: reply_deadline_s must be > 0 and shorter than one cycle");
  }
  for (std::size_t i = 0; i < kMotorCount; ++i) {
    const auto& m = config_.motors[i];
    if (m.can_id == config_.master_id || m.can_id > 0x7FF) {
      throw std::invalid_argument("motor " + m.name + ": CAN id " + hex_id(m.can_id) +
                                  " is invalid or equals the master id");
    }
    for (std::size_t j = 0; j < i; ++j) {
      if (config_.motors[j].can_id == m.can_id) {
        throw std::invalid_argument("motors " + config_.motors[j].name + " and " + m.name +
                                    " share CAN id " + hex_id(m.can_id));
      }
    }
    if (m.can_id > 0xFF)
      throw std::invalid_argument("motor " + m.name + ": reply byte 0 holds ids up to 0xFF only");
  }
  check_can_budget(kMotorCount, config_.cycle_rate_hz, config_.bitrate_bps,
                   config_.max_bus_utilisation, config_.bus_name);
}

int MiniCheetahMotorSet::motor_of(const CanFrame& reply) const noexcept {
  if (reply.id != config_.master_id || reply.dlc < 6) return -1;
  for (std::size_t i = 0; i < kMotorCount; ++i) {
    if (config_.motors[i].can_id == reply.data[0]) return static_cast<int>(i);
  }
  return -1;
}

void MiniCheetahMotorSet::store(std::size_t i, const MotorReply& r, std::int64_t stamp,
                                robot::MotorReading& out) noexcept {
  const auto& m = config_.motors[i];
  auto& tracker = trackers_[i];
  const double position_rad =
      track_position(tracker, m.ranges, r.position_rad, r.velocity_radps, stamp);
  if (tracker.mismatch) latched_faults_[i] |= robot::kMotorFaultBadReply;
  out.position_rad = m.direction * position_rad + m.offset_rad;
  out.velocity_radps = m.direction * r.velocity_radps;
  out.torque_nm = m.direction * r.torque_nm;
  out.stamp_mono_ns = stamp;
  out.fresh = true;
}

bool MiniCheetahMotorSet::exchange(std::size_t i, const CanFrame& frame, std::int64_t timeout_ns,
                                   MotorReply& reply) noexcept {
  if (bus_.send(frame) != CanIoStatus::kOk) return false;
  ++stats_[i].commands_sent;
  const std::int64_t deadline = bus_.now_mono_ns() + timeout_ns;
  CanFrame in;
  while (bus_.receive(in, deadline) == CanIoStatus::kOk) {
    if (motor_of(in) != static_cast<int>(i)) {
      ++unknown_frames_;
      continue;
    }
    if (!decode_reply(in, config_.motors[i].ranges, reply)) {
      ++stats_[i].bad_replies;
      continue;
    }
    ++stats_[i].replies;
    return true;
  }
  return false;
}

void MiniCheetahMotorSet::enable() {
  const std::int64_t timeout = to_ns_i(config_.enable_reply_timeout_s);
  drain(bus_.now_mono_ns());
  for (std::size_t i = 0; i < kMotorCount; ++i) {
    const auto& m = config_.motors[i];
    MotorReply reply;
    bool ok = false;
    for (int attempt = 0; attempt < config_.enable_attempts && !ok; ++attempt) {
      ok = exchange(i, encode_special(m.can_id, SpecialFrame::kEnterMotorMode), timeout, reply);
    }
    if (!ok) {
      disable();
      throw std::runtime_error("motor " + m.name + " (CAN id " + hex_id(m.can_id) + " on " +
                               config_.bus_name + ") did not answer enter-motor-mode after " +
                               std::to_string(config_.enable_attempts) + " attempts");
    }
    if (config_.zero_on_enable) {
      if (std::fabs(reply.velocity_radps) > config_.zero_max_speed_radps) {
        disable();
        throw std::runtime_error("motor " + m.name + ": refusing to set zero while moving at " +
                                 std::to_string(reply.velocity_radps) + " rad/s");
      }
      if (!exchange(i, encode_special(m.can_id, SpecialFrame::kSetZero), timeout, reply)) {
        disable();
        throw std::runtime_error("motor " + m.name + " (CAN id " + hex_id(m.can_id) +
                                 ") did not answer set-zero");
      }
    }
    stats_[i].consecutive_missed = 0;
    latched_faults_[i] = robot::kMotorFaultNone;
    trackers_[i] = PositionTrackerState{};
  }
  bus_.clear_bus_faults();
  enabled_ = true;
}

void MiniCheetahMotorSet::disable() noexcept {
  const std::int64_t timeout = to_ns_i(config_.enable_reply_timeout_s);
  MotorReply reply;
  for (std::size_t i = 0; i < kMotorCount; ++i) {
    exchange(
        i,
        encode_command(config_.motors[i].can_id, robot::MotorCommand{}, config_.motors[i].ranges),
        timeout, reply);
  }
  for (std::size_t i = 0; i < kMotorCount; ++i) {
    exchange(i, encode_special(config_.motors[i].can_id, SpecialFrame::kExitMotorMode), timeout,
             reply);
  }
  enabled_ = false;
}

void MiniCheetahMotorSet::drain(std::int64_t now_mono_ns) noexcept {
  CanFrame in;
  while (bus_.receive(in, now_mono_ns - 1) == CanIoStatus::kOk) {
    const int i = motor_of(in);
    if (i < 0) {
      ++unknown_frames_;
    } else {
      ++stats_[static_cast<std::size_t>(i)].late_replies;
    }
  }
}

DeviceStatus MiniCheetahMotorSet::cycle(const robot::MotorSetCommand& command,
                                        std::int64_t now_mono_ns,
                                        robot::MotorSetReading& reading) noexcept {
  for (auto& m : reading.motors) m.fresh = false;
  if (!enabled_) {
    for (std::size_t i = 0; i < kMotorCount; ++i)
      reading.motor_faults[i] = robot::kMotorFaultNotEnabled;
    reading.bus_faults = bus_.bus_faults();
    return DeviceStatus::kFault;
  }
  drain(now_mono_ns);
  for (std::size_t i = 0; i < kMotorCount; ++i) {
    const auto& m = config_.motors[i];
    const auto& c = command.motors[i];
    const robot::MotorCommand motor{m.direction * (c.position_rad - m.offset_rad),
                                    m.direction * c.velocity_radps, c.kp_nm_per_rad,
                                    c.kd_nm_s_per_rad, m.direction * c.torque_ff_nm};
    if (bus_.send(encode_command(m.can_id, motor, m.ranges)) == CanIoStatus::kOk)
      ++stats_[i].commands_sent;
  }
  std::array<bool, kMotorCount> got{};
  std::size_t remaining = kMotorCount;
  const std::int64_t deadline = now_mono_ns + reply_deadline_ns_;
  CanFrame in;
  while (remaining > 0 && bus_.receive(in, deadline) == CanIoStatus::kOk) {
    const int mi = motor_of(in);
    if (mi < 0) {
      ++unknown_frames_;
      continue;
    }
    const auto i = static_cast<std::size_t>(mi);
    MotorReply r;
    if (got[i]) {
      ++stats_[i].late_replies;  // a second reply this cycle: the previous cycle's, late
      continue;
    }
    if (!decode_reply(in, config_.motors[i].ranges, r)) {
      ++stats_[i].bad_replies;
      continue;
    }
    got[i] = true;
    --remaining;
    ++stats_[i].replies;
    store(i, r, in.stamp_mono_ns != 0 ? in.stamp_mono_ns : now_mono_ns, reading.motors[i]);
  }
  DeviceStatus status = DeviceStatus::kOk;
  for (std::size_t i = 0; i < kMotorCount; ++i) {
    auto& s = stats_[i];
    if (got[i]) {
      s.consecutive_missed = 0;
    } else {
      ++s.missed_replies;
      ++s.consecutive_missed;
      status = DeviceStatus::kDegraded;
      if (s.consecutive_missed >= static_cast<std::uint32_t>(config_.fault_after_missed)) {
        latched_faults_[i] |= robot::kMotorFaultNoReply;
      }
    }
    reading.motor_faults[i] = latched_faults_[i];
    reading.missed_replies[i] = s.missed_replies;
    if (latched_faults_[i] != robot::kMotorFaultNone) status = DeviceStatus::kFault;
  }
  reading.bus_faults = bus_.bus_faults();
  if (reading.bus_faults & (robot::kBusFaultBusOff | robot::kBusFaultTxFailed))
    status = DeviceStatus::kFault;
  if ((reading.bus_faults & robot::kBusFaultErrorPassive) && status == DeviceStatus::kOk)
    status = DeviceStatus::kDegraded;
  return status;
}

}  // namespace satyrr::robot_io
