#include "satyrr/robot_io/robot_io_config.hpp"

#include <stdexcept>
#include <string>

#include "satyrr/common/config_table_reader.hpp"
#include "satyrr/robot_io/can_budget.hpp"

namespace satyrr::robot_io {

namespace {
bool is_sign(double v) { return v == 1.0 || v == -1.0; }
bool is_vn100_baud(int baud) {
  switch (baud) {
    case 9600:
    case 19200:
    case 38400:
    case 57600:
    case 115200:
    case 128000:
    case 230400:
    case 460800:
    case 921600:
      return true;
    default:
      return false;
  }
}
}  // namespace

void check_rules(const ImuConfig& c, const fields::RuleCheck& r) {
  r.require(is_vn100_baud(c.baud), "baud", "not a VN-100 baud rate (9600 ... 921600)");
  r.require(c.fault_after_s > c.stale_after_s, "fault_after_s", "must exceed stale_after_s");
  r.require(is_sign(c.pitch_sign), "pitch_sign", "must be 1 or -1");
  r.require(is_sign(c.pitch_rate_sign), "pitch_rate_sign", "must be 1 or -1");
  r.require(c.time_offset_window_s > c.fault_after_s, "time_offset_window_s",
            "must exceed fault_after_s (a stalled read must not outlast the window)");
}

void check_rules(const RobotIoConfig& c, const fields::RuleCheck& r) {
  const MotorManagerConfig& m = c.motors;
  r.require(m.reply_deadline_s * m.cycle_rate_hz < 1.0, "motors.reply_deadline_s",
            "must be shorter than one cycle");
  for (std::size_t i = 0; i < robot::kMotorCount; ++i) {
    const MotorChannelConfig& ch = m.motors[i];
    const std::string at = "motors.channels[" + std::to_string(i) + "].";
    r.require(ch.name == kMotorChannelNames[i], at + "name",
              std::string("entry ") + std::to_string(i) + " must be " + kMotorChannelNames[i]);
    r.require(ch.can_id != m.master_id, at + "can_id", "equals can.master_id");
    for (std::size_t j = 0; j < i; ++j) {
      r.require(m.motors[j].can_id != ch.can_id, at + "can_id",
                "already used by " + m.motors[j].name);
    }
    r.require(is_sign(ch.direction), at + "direction", "must be 1 or -1");
  }
  try {
    check_can_budget(robot::kMotorCount, m.cycle_rate_hz, m.bitrate_bps, m.max_bus_utilisation,
                     m.bus_name);
  } catch (const std::invalid_argument& e) {
    r.require(false, "motors.cycle_rate_hz", e.what());
  }
}

RobotIoConfig parse_robot_io_config(config::ConfigSection s) {
  RobotIoConfig c;
  config::read_table(s, c);
  return c;
}

}  // namespace satyrr::robot_io
