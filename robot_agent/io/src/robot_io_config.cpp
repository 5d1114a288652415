#include "satyrr/robot_io/robot_io_config.hpp"

#include <numbers>
#include <stdexcept>

#include "satyrr/robot_io/can_budget.hpp"

namespace satyrr::robot_io {

using config::ConfigSection;
using config::Range;

namespace {
DeviceBackend motor_backend(ConfigSection& s) {
  const std::string b = s.choice("backend", "real", {"real", "sim_can", "sim_plant", "sim"});
  if (b == "sim_can") return DeviceBackend::kSimCan;
  return b == "real" ? DeviceBackend::kReal : DeviceBackend::kSimPlant;
}
DeviceBackend imu_backend(ConfigSection& s) {
  const std::string b = s.choice("backend", "real", {"real", "sim_packets", "sim_plant", "sim"});
  if (b == "sim_packets") return DeviceBackend::kSimPackets;
  return b == "real" ? DeviceBackend::kReal : DeviceBackend::kSimPlant;
}
double sign(ConfigSection& s, const std::string& key) {
  const double v = s.number(key, 1.0);
  if (v != 1.0 && v != -1.0) s.fail(key, "must be 1 or -1");
  return v;
}
}  // namespace

MotorRanges parse_motor_ranges(ConfigSection s) {
  MotorRanges r;
  r.position_max_rad = s.number("position_max_rad", r.position_max_rad, Range::positive());
  r.position_beyond_max =
      s.choice("position_beyond_max", "wrap", {"wrap", "saturate"}) == "saturate"
          ? PositionBeyondRange::kSaturate
          : PositionBeyondRange::kWrap;
  r.velocity_max_radps = s.number("velocity_max_radps", r.velocity_max_radps, Range::positive());
  r.kp_max_nm_per_rad = s.number("kp_max_nm_per_rad", r.kp_max_nm_per_rad, Range::positive());
  r.kd_max_nm_s_per_rad = s.number("kd_max_nm_s_per_rad", r.kd_max_nm_s_per_rad, Range::positive());
  r.torque_max_nm = s.number("torque_max_nm", r.torque_max_nm, Range::positive());
  s.finish();
  return r;
}

RobotIoConfig parse_robot_io_config(ConfigSection s) {
  RobotIoConfig c;
  auto& m = c.motors;
  auto can = s.section("can");
  m.bus_name = can.string("interface", "can0");
  m.bitrate_bps = can.number("bitrate_bps", 1e6, Range::positive());
  m.master_id = static_cast<std::uint32_t>(can.integer("master_id", 0, 0, 0x7FF));
  m.max_bus_utilisation = can.number("max_utilisation", 0.9, {0.0, 1.0, false, true});
  can.finish();

  auto motors = s.section("motors");
  c.motors_backend = motor_backend(motors);
  m.cycle_rate_hz = motors.number("cycle_rate_hz", 833.0, Range::positive());
  m.reply_deadline_s = motors.number("reply_deadline_s", 0.0008, Range::positive());
  m.fault_after_missed = static_cast<int>(motors.integer("fault_after_missed", 3, 1, 3));
  m.enable_reply_timeout_s = motors.number("enable_reply_timeout_s", 0.05, Range::positive());
  m.enable_attempts = static_cast<int>(motors.integer("enable_attempts", 3, 1, 20));
  m.zero_on_enable = motors.boolean("zero_on_enable", false);
  m.zero_max_speed_radps = motors.number("zero_max_speed_radps", 0.05, Range::positive());
  if (m.reply_deadline_s * m.cycle_rate_hz >= 1.0)
    motors.fail("reply_deadline_s", "must be shorter than one cycle");
  const char* names[] = {"hip_left", "hip_right", "wheel_left", "wheel_right"};
  auto channels = motors.sections("channels");
  if (channels.size() != robot::kMotorCount) {
    motors.fail(
        "channels",
        "needs exactly 4 entries: hip_left, hip_right, wheel_left, wheel_right (in that order)");
  }
  for (std::size_t i = 0; i < robot::kMotorCount; ++i) {
    auto& ch = channels[i];
    auto& out = m.motors[i];
    out.name = ch.string("name", names[i]);
    if (out.name != names[i])
      ch.fail("name", std::string("entry ") + std::to_string(i) + " must be " + names[i]);
    out.can_id =
        static_cast<std::uint32_t>(ch.integer("can_id", static_cast<std::int64_t>(i + 1), 1, 0xFF));
    if (out.can_id == m.master_id) ch.fail("can_id", "equals can.master_id");
    for (std::size_t j = 0; j < i; ++j) {
      if (m.motors[j].can_id == out.can_id)
        ch.fail("can_id", "already used by " + m.motors[j].name);
    }
    out.direction = sign(ch, "direction");
    out.offset_rad = ch.number("offset_rad", 0.0, Range::closed(-6.3, 6.3));
    out.ranges = parse_motor_ranges(ch.section("ranges"));
    ch.finish();
  }
  try {
    check_can_budget(robot::kMotorCount, m.cycle_rate_hz, m.bitrate_bps, m.max_bus_utilisation,
                     m.bus_name);
  } catch (const std::invalid_argument& e) {
    motors.fail("cycle_rate_hz", e.what());
  }
  motors.finish();

  auto imu = s.section("imu");
  c.imu.backend = imu_backend(imu);
  c.imu.port = imu.string("port", c.imu.port);
  c.imu.baud = static_cast<int>(imu.integer("baud", 921600, 9600, 921600));
  switch (c.imu.baud) {
    case 9600:
    case 19200:
    case 38400:
    case 57600:
    case 115200:
    case 128000:
    case 230400:
    case 460800:
    case 921600:
      break;
    default:
      imu.fail("baud", "not a VN-100 baud rate (9600 ... 921600)");
  }
  c.imu.stale_after_s = imu.number("stale_after_s", c.imu.stale_after_s, Range::positive());
  c.imu.fault_after_s = imu.number("fault_after_s", c.imu.fault_after_s, Range::positive());
  if (c.imu.fault_after_s <= c.imu.stale_after_s)
    imu.fail("fault_after_s", "must exceed stale_after_s");
  c.imu.pitch_sign = sign(imu, "pitch_sign");
  const std::string axis = imu.choice("pitch_rate_axis", "y", {"x", "y", "z"});
  c.imu.pitch_rate_axis = axis == "x" ? 0 : axis == "y" ? 1 : 2;
  c.imu.pitch_rate_sign = sign(imu, "pitch_rate_sign");
  c.imu.max_angle_rad =
      imu.number("max_angle_rad", c.imu.max_angle_rad, Range{0.0, std::numbers::pi, false, true});
  c.imu.max_rate_radps =
      imu.number("max_rate_radps", c.imu.max_rate_radps, Range{0.0, 100.0, false, true});
  c.imu.max_accel_mps2 =
      imu.number("max_accel_mps2", c.imu.max_accel_mps2, Range{0.0, 1000.0, false, true});
  c.imu.frozen_time_after_samples = static_cast<int>(
      imu.integer("frozen_time_after_samples", c.imu.frozen_time_after_samples, 1, 1000));
  c.imu.time_offset_window_s =
      imu.number("time_offset_window_s", c.imu.time_offset_window_s, Range::closed(0.1, 60.0));
  if (c.imu.time_offset_window_s <= c.imu.fault_after_s) {
    imu.fail("time_offset_window_s",
             "must exceed fault_after_s (a stalled read must not outlast the window)");
  }
  imu.finish();
  s.finish();
  return c;
}

}  // namespace satyrr::robot_io
