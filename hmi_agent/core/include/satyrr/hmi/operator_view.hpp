#pragma once
// What the operator sees of the robot (as the paper's pilots did through FPV goggles): given
// to the HMI device before each read, so that a simulated operator can act on it.

namespace satyrr::hmi {

struct OperatorView {
  bool robot_valid = false;
  bool robot_driving =
      false;  // link up, robot teleoperated or degraded (else: stand upright to arm)
  double position_m = 0.0;
  double velocity_mps = 0.0;
};

}  // namespace satyrr::hmi
