#include "satyrr/robot_io/robot_io_config.hpp"

#include <gtest/gtest.h>

using satyrr::config::ConfigError;
using satyrr::config::ConfigSection;
using namespace satyrr::robot_io;

TEST(RobotIoConfig, when_deployed_file_parsed_expect_classic_ranges_and_ids) {
  const auto c = parse_robot_io_config(ConfigSection::load_file(SATYRR_ROBOT_IO_YAML));
  EXPECT_EQ(c.motors.bus_name, "can0");
  EXPECT_EQ(c.motors.motors[3].can_id, 4U);
  EXPECT_EQ(c.motors.motors[1].direction, -1.0);
  EXPECT_EQ(c.motors.motors[0].ranges.torque_max_nm, 18.0);
  EXPECT_EQ(c.imu.baud, 921600);
  EXPECT_EQ(c.imu.port, "/dev/ttyUSB0");
  EXPECT_EQ(c.motors_backend, DeviceBackend::kReal);
  EXPECT_EQ(c.imu.backend, DeviceBackend::kReal);
}

TEST(RobotIoConfig, when_can_ids_repeat_expect_error_naming_key) {
  const std::string yaml = R"(motors:
  channels:
    - {name: hip_left, can_id: 1}
    - {name: hip_right, can_id: 2}
    - {name: wheel_left, can_id: 2}
    - {name: wheel_right, can_id: 4}
)";
  try {
    parse_robot_io_config(ConfigSection::load_string(yaml, "t.yaml"));
    FAIL();
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("can_id"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("hip_right"), std::string::npos) << e.what();
  }
}

TEST(RobotIoConfig, when_rate_exceeds_can_budget_expect_clear_refusal) {
  const std::string yaml = R"(motors:
  cycle_rate_hz: 1500
  reply_deadline_s: 0.0005
  channels: [{name: hip_left}, {name: hip_right}, {name: wheel_left}, {name: wheel_right}]
)";
  try {
    parse_robot_io_config(ConfigSection::load_string(yaml, "t.yaml"));
    FAIL();
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("CAN budget"), std::string::npos) << e.what();
  }
}

TEST(RobotIoConfig, when_unknown_key_or_bad_baud_expect_error) {
  EXPECT_THROW(parse_robot_io_config(ConfigSection::load_string(
                   "imu: {baud: 1000}\nmotors: {channels: [{}, {}, {}, {}]}\n", "t.yaml")),
               ConfigError);
  EXPECT_THROW(
      parse_robot_io_config(ConfigSection::load_string("can: {interfcae: can1}\n", "t.yaml")),
      ConfigError);
}

TEST(RobotIoConfig, when_backends_named_expect_each_device_gets_its_own) {
  const std::string channels =
      "  channels: [{name: hip_left}, {name: hip_right}, {name: wheel_left}, {name: "
      "wheel_right}]\n";
  auto parse = [&](const std::string& motors, const std::string& imu) {
    return parse_robot_io_config(ConfigSection::load_string(
        "motors:\n  backend: " + motors + "\n" + channels + "imu: {backend: " + imu + "}\n",
        "t.yaml"));
  };
  const auto a = parse("sim_can", "sim_packets");
  EXPECT_EQ(a.motors_backend, DeviceBackend::kSimCan);
  EXPECT_EQ(a.imu.backend, DeviceBackend::kSimPackets);
  const auto b = parse("sim_plant", "sim_plant");
  EXPECT_EQ(b.motors_backend, DeviceBackend::kSimPlant);
  EXPECT_EQ(b.imu.backend, DeviceBackend::kSimPlant);
  const auto c = parse("real", "real");
  EXPECT_EQ(c.motors_backend, DeviceBackend::kReal);
  EXPECT_EQ(c.imu.backend, DeviceBackend::kReal);
  const auto d = parse("sim", "sim");
  EXPECT_EQ(d.motors_backend, DeviceBackend::kSimPlant) << "sim: the former name of sim_plant";
  EXPECT_EQ(d.imu.backend, DeviceBackend::kSimPlant);
  EXPECT_THROW(parse("sim_packets", "real"), ConfigError)
      << "sim_packets is an IMU backend, not a motor one";
  EXPECT_THROW(parse("real", "sim_can"), ConfigError)
      << "sim_can is a motor backend, not an IMU one";
}

TEST(RobotIoConfig, when_imu_plausibility_bounds_given_expect_read_and_validated) {
  const std::string channels = "motors: {channels: [{}, {}, {}, {}]}\n";
  const auto c = parse_robot_io_config(
      ConfigSection::load_string(channels + "imu: {max_angle_rad: 1.5, max_rate_radps: 20, "
                                            "max_accel_mps2: 80, frozen_time_after_samples: 2}\n",
                                 "t.yaml"));
  EXPECT_DOUBLE_EQ(c.imu.max_angle_rad, 1.5);
  EXPECT_DOUBLE_EQ(c.imu.max_rate_radps, 20.0);
  EXPECT_DOUBLE_EQ(c.imu.max_accel_mps2, 80.0);
  EXPECT_EQ(c.imu.frozen_time_after_samples, 2);
  const auto deployed = parse_robot_io_config(ConfigSection::load_file(SATYRR_ROBOT_IO_YAML));
  EXPECT_DOUBLE_EQ(deployed.imu.max_angle_rad, 3.141592653589793);
  EXPECT_EQ(deployed.imu.frozen_time_after_samples, 4);
  for (const char* bad :
       {"max_angle_rad: 0", "max_angle_rad: 3.2", "max_rate_radps: -1", "max_accel_mps2: .nan",
        "frozen_time_after_samples: 0", "frozen_time_after_samples: 1.5"}) {
    SCOPED_TRACE(bad);
    try {
      parse_robot_io_config(
          ConfigSection::load_string(channels + "imu: {" + bad + "}\n", "t.yaml"));
      ADD_FAILURE() << "accepted";
    } catch (const ConfigError& e) {
      const std::string key = std::string(bad).substr(0, std::string(bad).find(':'));
      EXPECT_EQ(e.key(), "imu." + key) << e.what();
    }
  }
}

TEST(RobotIoConfig,
     when_position_beyond_max_given_per_motor_expect_each_motor_its_own_and_bad_names_refused) {
  const std::string yaml = R"(motors:
  channels:
    - {name: hip_left}
    - {name: hip_right, ranges: {position_beyond_max: wrap}}
    - {name: wheel_left, ranges: {position_max_rad: 12.5, position_beyond_max: saturate}}
    - {name: wheel_right, ranges: {position_beyond_max: wrap}}
)";
  const auto c = parse_robot_io_config(ConfigSection::load_string(yaml, "t.yaml"));
  EXPECT_EQ(c.motors.motors[0].ranges.position_beyond_max, PositionBeyondRange::kWrap)
      << "the stock firmware's";
  EXPECT_EQ(c.motors.motors[1].ranges.position_beyond_max, PositionBeyondRange::kWrap);
  EXPECT_EQ(c.motors.motors[2].ranges.position_beyond_max, PositionBeyondRange::kSaturate);
  EXPECT_EQ(c.motors.motors[3].ranges.position_beyond_max, PositionBeyondRange::kWrap);
  const std::string bad = R"(motors:
  channels:
    - {name: hip_left}
    - {name: hip_right}
    - {name: wheel_left,
       ranges: {position_beyond_max: clamp}}
    - {name: wheel_right}
)";
  try {
    parse_robot_io_config(ConfigSection::load_string(bad, "t.yaml"));
    FAIL() << "accepted";
  } catch (const ConfigError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("t.yaml:6"), std::string::npos) << what;
    EXPECT_NE(what.find("position_beyond_max"), std::string::npos) << what;
  }
  // Every shipped config names the behaviour of every motor explicitly.
  const auto deployed = parse_robot_io_config(ConfigSection::load_file(SATYRR_ROBOT_IO_YAML));
  for (const auto& m : deployed.motors.motors) {
    EXPECT_EQ(m.ranges.position_beyond_max, PositionBeyondRange::kWrap) << m.name;
  }
}

TEST(RobotIoConfig,
     when_imu_time_offset_window_given_expect_read_and_validated_against_fault_after_s) {
  const std::string channels = "motors: {channels: [{}, {}, {}, {}]}\n";
  const auto c = parse_robot_io_config(
      ConfigSection::load_string(channels + "imu: {time_offset_window_s: 5}\n", "t.yaml"));
  EXPECT_DOUBLE_EQ(c.imu.time_offset_window_s, 5.0);
  for (const char* bad : {"time_offset_window_s: 0", "time_offset_window_s: 61",
                          "time_offset_window_s: 0.2, fault_after_s: 0.5"}) {
    SCOPED_TRACE(bad);
    try {
      parse_robot_io_config(
          ConfigSection::load_string(channels + "imu: {" + bad + "}\n", "t.yaml"));
      ADD_FAILURE() << "accepted";
    } catch (const ConfigError& e) {
      EXPECT_EQ(e.key(), "imu.time_offset_window_s") << e.what();
    }
  }
}
