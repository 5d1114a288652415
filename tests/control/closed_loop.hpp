#pragma once
// Test harness: BalanceController on the lock-step SimulatedRobot, run by the agent's own
// loop (RobotLoop with ControllerCore: a direct reference, no safety supervisor), recording
// the ground truth.
#include <algorithm>
#include <cmath>
#include <vector>

#include "satyrr/robot/control/balance_controller.hpp"
#include "satyrr/robot/loop/controller_core.hpp"
#include "satyrr/robot/loop/robot_loop.hpp"
#include "satyrr/robot/sim/simulated_robot.hpp"

namespace satyrr::test {

namespace sc = robot::control;
namespace ss = robot::sim;

struct Sample {
  double t_s;
  ss::PlantState truth;
  sc::ControlStatus status;
};

class ClosedLoop {
 public:
  ClosedLoop(const sc::ControlConfig& control, const ss::SimConfig& sim)
      : sim_(sim), loop_(sim_, robot::loop_period_from_seconds(control.loop_period_s), control) {
    sim_.motors().enable();
  }

  void step(const sc::ReferenceCommand& command) {
    loop_.core().set_reference(command);
    loop_.step(sim_.now_mono_ns(), sim_.now_mono_ns());
    trace.push_back({sim_.plant().time_s(), sim_.truth(), loop_.output().control});
  }
  void run(double seconds, const sc::ReferenceCommand& command) {
    const auto n = static_cast<int>(std::lround(seconds / loop_.period().dt_s));
    for (int i = 0; i < n; ++i) step(command);
  }

  ss::SimulatedRobot& sim() { return sim_; }
  sc::BalanceController& controller() { return loop_.core().controller(); }

  // Queries over the trace.
  double max_abs_pitch_rad() const {
    double m = 0.0;
    for (const auto& s : trace) m = std::max(m, std::abs(s.truth.pitch_rad));
    return m;
  }
  bool ever_fallen() const {
    return std::any_of(trace.begin(), trace.end(), [](const Sample& s) { return s.status.fallen; });
  }
  bool ever_wheel_saturated() const {
    return std::any_of(trace.begin(), trace.end(),
                       [](const Sample& s) { return s.status.wheel_torque_saturated; });
  }
  // Last time |f(sample)| > tol, or 0 when never.
  template <class F>
  double last_time_outside(F f, double tol) const {
    double t = 0.0;
    for (const auto& s : trace) {
      if (std::abs(f(s)) > tol) t = s.t_s;
    }
    return t;
  }
  double max_abs_wheel_torque_nm() const {
    double m = 0.0;
    for (const auto& s : trace) {
      m = std::max(
          {m, std::abs(s.status.wheel_torque_nm[0]), std::abs(s.status.wheel_torque_nm[1])});
    }
    return m;
  }

  std::vector<Sample> trace;

 private:
  ss::SimulatedRobot sim_;
  robot::RobotLoop<robot::ControllerCore> loop_;
};

inline sc::ReferenceCommand stop_command() {
  sc::ReferenceCommand c;
  c.setpoint.mode = TeleopMode::kStop;
  c.valid = true;
  return c;
}

inline sc::ReferenceCommand velocity_command(double v_mps, double yaw_rate_radps = 0.0) {
  sc::ReferenceCommand c;
  c.setpoint.mode = TeleopMode::kVelocity;
  c.setpoint.forward_velocity_mps = v_mps;
  c.setpoint.yaw_rate_radps = yaw_rate_radps;
  c.valid = true;
  return c;
}

inline sc::ControlConfig default_control() { return sc::default_control_config(sc::RobotModel{}); }
inline sc::ControlConfig paper_k_control() {
  sc::ControlConfig c = default_control();
  c.lqr.source = sc::GainSource::kFixed;
  return c;
}
inline ss::SimConfig default_sim() { return ss::default_sim_config(sc::RobotModel{}); }

}  // namespace satyrr::test
