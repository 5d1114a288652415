#pragma once
// A scripted command profile: piecewise-linear in time between waypoints, holding the last
// one (or repeating the whole script). Used until the operator's devices drive the HMI, and
// by tests and demos that need a known command stream. Pure: time in, command out.
#include <cstddef>
#include <vector>

namespace satyrr::hmi {

struct ScriptPoint {
  double t_s = 0.0;
  double forward_velocity_mps = 0.0;
  double yaw_rate_radps = 0.0;
};

struct ScriptedProfile {
  std::vector<ScriptPoint> points;  // strictly increasing t_s, at least one point
  bool repeat = false;
};

struct ScriptOutput {
  double forward_velocity_mps = 0.0;
  double yaw_rate_radps = 0.0;
};

ScriptOutput evaluate(const ScriptedProfile& p, double t_s);

}  // namespace satyrr::hmi
