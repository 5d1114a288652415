#include <gtest/gtest.h>

#include <stdexcept>

#include "satyrr/robot_sim_io/sim_bus_config_yaml.hpp"

using satyrr::config::ConfigError;
using satyrr::config::ConfigSection;
using namespace satyrr::robot_sim_io;

TEST(SimBusConfig, when_section_given_expect_values_and_defaults) {
  const auto c = parse_sim_bus_config(
      ConfigSection::load_string("latency_s: 0.0002\ndrop_probability: 0.01\nseed: 9\nimu: "
                                 "{max_chunks: 4, corrupt_probability: 0.05}\n",
                                 "t.yaml"));
  EXPECT_EQ(c.latency_s, 0.0002);
  EXPECT_EQ(c.drop_probability, 0.01);
  EXPECT_EQ(c.seed, 9U);
  EXPECT_EQ(c.firmware_timeout_s, 0.05);
  EXPECT_EQ(c.imu.max_chunks, 4);
  EXPECT_EQ(c.imu.corrupt_probability, 0.05);
  EXPECT_EQ(c.imu.garbage_probability, 0.0);
}

TEST(SimBusConfig, when_probability_out_of_range_or_key_unknown_expect_error_naming_key) {
  try {
    parse_sim_bus_config(ConfigSection::load_string("drop_probability: 1.0\n", "t.yaml"));
    FAIL();
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("drop_probability"), std::string::npos) << e.what();
  }
  EXPECT_THROW(parse_sim_bus_config(ConfigSection::load_string("imu: {chunks: 3}\n", "t.yaml")),
               ConfigError);
  EXPECT_THROW(parse_sim_bus_config(ConfigSection::load_string(
                   "latency_s: 0.01\nfirmware_timeout_s: 0.015\n", "t.yaml")),
               ConfigError);
}

TEST(SimBusConfig,
     when_built_in_code_expect_defaults_valid_and_bad_values_named_with_field_and_value) {
  EXPECT_NO_THROW(SimBusConfig{}.validate());
  SimBusConfig c;
  c.imu.max_chunks = 0;
  try {
    c.validate();
    FAIL() << "max_chunks 0 must be refused";
  } catch (const std::invalid_argument& e) {
    EXPECT_STREQ(e.what(), "sim_bus.imu.max_chunks: must be in [1, 64] (got 0)");
  }
  c = SimBusConfig{};
  c.latency_s = 0.01;
  c.firmware_timeout_s = 0.015;
  EXPECT_THROW(c.validate(), std::invalid_argument);
  c.firmware_timeout_s = 0.0;  // no firmware timeout
  EXPECT_NO_THROW(c.validate());
}
