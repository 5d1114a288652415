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
  int inject_silent_motor = -1;  // robot::Motor index
  double inject_silent_after_s = -1.0;
  double inject_imu_stop_after_s = -1.0;
  // A horizontal push on the simulated body's CoM (plant.hpp; force feedback tests): push_n
  // from push_after_s (plant time since start) for push_duration_s, repeated every
  // push_period_s (0: once). push_after_s < 0: never.
  double inject_push_n = 0.0;
  double inject_push_after_s = -1.0;
  double inject_push_duration_s = 0.5;
  double inject_push_period_s = 0.0;
};

// Force feedback (FORCE_FEEDBACK.md): the disturbance observer's estimate on ForceFeedback.
struct ForceFeedbackPublishConfig {
  bool enabled = true;
  double rate_hz = 250.0;  // >= 200 Hz (issue 19), at most the loop rate
};

struct RobotAgentConfig {
  agent::AgentBaseConfig base;
  std::string model_file;
  control::RobotModel model;
  control::ControlConfig control;
  sim::SimConfig sim;
  DevicesConfig devices;
  robot_io::RobotIoConfig io;
  robot_sim_io::SimBusConfig
      sim_bus;  // the virtual CAN bus and VN-100 stream (sim_can / sim_packets)
  safety::SafetyConfig safety;
  ForceFeedbackPublishConfig force_feedback;
};

// Throws config::ConfigError naming file, line and key.
RobotAgentConfig load_robot_agent_config(const std::string& path,
                                         const std::vector<std::string>& overrides = {});

}  // namespace satyrr::robot
