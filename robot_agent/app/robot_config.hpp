#pragma once
// robot_agent's configuration file (deploy/config/robot.yaml): the shared agent sections,
// the robot model + controller + plant simulation (`model_file`, default robot_model.yaml),
// the devices (`io`), and the safety supervisor (`safety`).
#include <string>
#include <vector>

#include "satyrr/agent/agent_config.hpp"
#include "satyrr/robot/control/control_config.hpp"
#include "satyrr/robot/control/robot_model.hpp"
#include "satyrr/robot/safety/safety_config.hpp"
#include "satyrr/robot/sim/sim_config.hpp"
#include "satyrr/robot_io/robot_io_config.hpp"
#include "satyrr/robot_sim_io/sim_bus_config.hpp"

namespace satyrr::robot {

struct DevicesConfig {
  bool sim_lock_step = true;  // simulated plant: one loop period per step (else real time)
  // Local e-stop input on the robot computer: asserted while this file exists; reset by
  // creating "<file>.reset" (consumed) once the e-stop file is gone. Empty: none.
  std::string local_estop_file;
  // Test-only fault injection into simulated devices (never on hardware): a motor that
  // stops answering on the virtual CAN bus, an IMU whose samples stop. < 0: never.
  int inject_silent_motor = -1;       // robot::Motor index
  double inject_silent_after_s = -1.0;
  double inject_imu_stop_after_s = -1.0;
};

struct RobotAgentConfig {
  agent::AgentBaseConfig base;
  std::string model_file;
  control::RobotModel model;
  control::ControlConfig control;
  sim::SimConfig sim;
  DevicesConfig devices;
  robot_io::RobotIoConfig io;
  robot_sim_io::SimBusConfig sim_bus;  // the virtual CAN bus and VN-100 stream (sim_can / sim_packets)
  safety::SafetyConfig safety;
};

// Throws config::ConfigError naming file, line and key.
RobotAgentConfig load_robot_agent_config(const std::string& path, const std::vector<std::string>& overrides = {});

}  // namespace satyrr::robot
