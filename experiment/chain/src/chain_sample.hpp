#pragma once
// What the run's observer sees of the chain after each robot step.
#include "satyrr/common/teleop_setpoint.hpp"
#include "satyrr/experiment/pilot_model.hpp"
#include "satyrr/hmi/hmi_pipeline.hpp"
#include "satyrr/robot/loop/robot_step.hpp"
#include "satyrr/robot/sim/plant.hpp"

namespace satyrr::experiment {

struct ChainSample {
  const robot::RobotStepOutput& robot;  // the robot's step
  const TeleopSetpoint& command;        // the newest command the robot received
  const robot::sim::Plant& plant;       // the truth
  const hmi::HmiStepOutput& hmi;        // the HMI's newest pipeline step
  const PilotWish& wish;                // the pilot's newest wish
};

}  // namespace satyrr::experiment
