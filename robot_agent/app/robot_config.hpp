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

namespace satyrr::robot {

struct DevicesConfig {
  bool sim_lock_step = true;  // simulated plant: one loop period per step (else real time)
  // Local e-stop input on the robot computer: asserted while this file exists; reset by
  // creating "<file>.reset" (consumed) once the e-stop file is gone. Empty: none.
  std::string local_estop_file;
};

struct RobotAgentConfig {
  agent::AgentBaseConfig base;
  std::string model_file;
  control::RobotModel model;
  control::ControlConfig control;
  sim::SimConfig sim;
  DevicesConfig devices;
  robot_io::RobotIoConfig io;
  safety::SafetyConfig safety;
};

// Throws config::ConfigError naming file, line and key.
RobotAgentConfig load_robot_agent_config(const std::string& path, const std::vector<std::string>& overrides = {});

}  // namespace satyrr::robot
