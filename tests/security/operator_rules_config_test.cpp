// Issue 14, restart is not re-enable, through the agents' real config loaders: real motors
// never balance by themselves (safety.balance_start: automatic refused), a real HMI backend
// never arms by itself (operator.auto_arm refused), the check-in period is validated; each
// refusal names file, line and key (exit 2 in the mains).
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "hmi_agent_config.hpp"
#include "robot_config.hpp"
#include "satyrr/common/config_reader.hpp"

namespace {

using satyrr::config::ConfigError;

int line_of(const std::string& file, const std::string& needle) {
  std::ifstream f(file);
  std::string line;
  for (int n = 1; std::getline(f, line); ++n) {
    if (line.find(needle) != std::string::npos) return n;
  }
  return 0;
}

TEST(OperatorRulesConfig,
     when_real_motors_and_balance_start_automatic_expect_refusal_naming_file_line_and_key) {
  const std::string file = SATYRR_CONFIG_DIR "/robot.yaml";
  try {
    satyrr::robot::load_robot_agent_config(
        file, {"io.motors.backend=real", "security.allow_insecure=true"});
    FAIL() << "automatic balancing accepted with real motors";
  } catch (const ConfigError& e) {
    EXPECT_EQ(e.key(), "safety.balance_start");
    EXPECT_EQ(e.file(), file);
    EXPECT_EQ(e.line(), line_of(file, "  balance_start: automatic"));
    EXPECT_NE(std::string(e.what()).find("operator's enable"), std::string::npos) << e.what();
  }
  const auto ok = satyrr::robot::load_robot_agent_config(
      file, {"io.motors.backend=real", "security.allow_insecure=true",
             "safety.balance_start=operator_enable"});
  EXPECT_EQ(ok.safety.balance_start, satyrr::robot::safety::BalanceStart::kOperatorEnable);
  // Simulated motors may balance by themselves.
  EXPECT_EQ(satyrr::robot::load_robot_agent_config(file).safety.balance_start,
            satyrr::robot::safety::BalanceStart::kAutomatic);
}

// The MuJoCo plant is simulation only (issue 31 item 4): any real device refuses it, by key.
TEST(OperatorRulesConfig, when_real_devices_and_sim_plant_mujoco_expect_refusal_naming_the_key) {
  const std::string file = SATYRR_CONFIG_DIR "/robot.yaml";
  for (const std::string real : {"io.motors.backend=real", "io.imu.backend=real"}) {
    try {
      satyrr::robot::load_robot_agent_config(
          file, {real, "security.allow_insecure=true", "safety.balance_start=operator_enable",
                 "devices.sim_plant=mujoco"});
      FAIL() << "the MuJoCo plant accepted with " << real;
    } catch (const ConfigError& e) {
      EXPECT_EQ(e.key(), "devices.sim_plant") << e.what();
      EXPECT_NE(std::string(e.what()).find("simulation only"), std::string::npos) << e.what();
    }
  }
  EXPECT_EQ(satyrr::robot::load_robot_agent_config(file, {"devices.sim_plant=mujoco"}).sim.backend,
            satyrr::robot::sim::PlantBackend::kMujoco);
  EXPECT_EQ(satyrr::robot::load_robot_agent_config(file).sim.backend,
            satyrr::robot::sim::PlantBackend::kAnalytic);
}

TEST(OperatorRulesConfig,
     when_the_packaged_robot_config_is_loaded_expect_enable_required_and_latch_store_required) {
  const std::string file = SATYRR_PACKAGED_ETC "/robot.yaml";
  std::ifstream f(file);
  std::stringstream ss;
  ss << f.rdbuf();
  const std::string text = ss.str();
  EXPECT_NE(text.find("\n  balance_start: operator_enable"), std::string::npos);
  EXPECT_NE(text.find("\n  latch_store_required: true"), std::string::npos);
  EXPECT_NE(text.find("\n  operator_checkin_timeout_s: 0.5"), std::string::npos);
}

class HmiBackendTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = std::filesystem::path(::testing::TempDir()) / "operator_rules_hmi";
    std::filesystem::create_directories(dir_);
    std::ifstream in(SATYRR_CONFIG_DIR "/hmi_devices.yaml");
    std::stringstream ss;
    ss << in.rdbuf();
    std::string text = ss.str();
    const auto at = text.find("hmi_device: sim");
    ASSERT_NE(at, std::string::npos);
    text.replace(at, 15, "hmi_device: iocontroller");
    devices_ = (dir_ / "hmi_devices.yaml").string();
    std::ofstream(devices_) << text;
  }
  void TearDown() override { std::filesystem::remove_all(dir_); }
  std::filesystem::path dir_;
  std::string devices_;
};

TEST_F(
    HmiBackendTest,
    when_the_io_controller_is_the_backend_and_auto_arm_is_on_expect_refusal_naming_file_line_and_key) {
  const std::string file = SATYRR_CONFIG_DIR "/hmi.yaml";
  const std::vector<std::string> real = {"devices_file=" + devices_, "goal.enabled=false",
                                         "security.allow_insecure=true"};
  try {
    satyrr::hmi::load_hmi_agent_config(file, real);
    FAIL() << "auto_arm accepted with the I/O controller";
  } catch (const ConfigError& e) {
    EXPECT_EQ(e.key(), "operator.auto_arm");
    EXPECT_EQ(e.file(), file);
    EXPECT_EQ(e.line(), line_of(file, "  auto_arm: true"));
    EXPECT_NE(std::string(e.what()).find("I/O controller"), std::string::npos) << e.what();
  }
  auto manual = real;
  manual.push_back("operator.auto_arm=false");
  EXPECT_FALSE(satyrr::hmi::load_hmi_agent_config(file, manual).op.auto_arm);
  // The simulated HMI may arm by itself.
  EXPECT_TRUE(satyrr::hmi::load_hmi_agent_config(file).op.auto_arm);
}

TEST(OperatorRulesConfig,
     when_the_checkin_period_is_outside_10_to_100_hz_expect_refusal_naming_the_key) {
  const std::string file = SATYRR_CONFIG_DIR "/hmi.yaml";
  EXPECT_DOUBLE_EQ(satyrr::hmi::load_hmi_agent_config(file).op.checkin_period_s, 0.05);
  for (const char* bad : {"0.5", "0.2", "0.001", "0"}) {
    try {
      satyrr::hmi::load_hmi_agent_config(file, {std::string("operator.checkin_period_s=") + bad});
      ADD_FAILURE() << bad << " accepted";
    } catch (const ConfigError& e) {
      EXPECT_EQ(e.key(), "operator.checkin_period_s") << e.what();
    }
  }
}

}  // namespace
