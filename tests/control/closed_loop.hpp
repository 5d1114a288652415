#pragma once
// Test harness: BalanceController on the lock-step SimulatedRobot, through the device
// interfaces exactly as the agent's loop uses them, recording the ground truth.
#include <algorithm>
#include <cmath>
#include <vector>

#include "satyrr/robot/control/balance_controller.hpp"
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
      : period_s_(control.loop_period_s), sim_(sim), ctl_(control) {
    sim_.motors().enable();
  }

  void step(const sc::ReferenceCommand& command) {
    const std::int64_t now = sim_.now_mono_ns();
    sim_.motors().cycle(cmd_, now, reading_);
    sim_.imu().poll(now, imu_);
    ctl_.step({reading_, imu_, command, now, period_s_}, out_);
    cmd_ = out_.command;
    sim_.tick(period_s_);
    trace.push_back({sim_.plant().time_s(), sim_.truth(), out_.status});
  }
  void run(double seconds, const sc::ReferenceCommand& command) {
    const auto n = static_cast<int>(std::lround(seconds / period_s_));
    for (int i = 0; i < n; ++i) step(command);
  }

  ss::SimulatedRobot& sim() { return sim_; }
  sc::BalanceController& controller() { return ctl_; }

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
    return std::any_of(trace.begin(), trace.end(), [](const Sample& s) { return s.status.wheel_torque_saturated; });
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
      m = std::max({m, std::abs(s.status.wheel_torque_nm[0]), std::abs(s.status.wheel_torque_nm[1])});
    }
    return m;
  }

  std::vector<Sample> trace;

 private:
  double period_s_;
  ss::SimulatedRobot sim_;
  sc::BalanceController ctl_;
  robot::MotorSetCommand cmd_{};
  robot::MotorSetReading reading_{};
  robot::ImuSample imu_{};
  sc::ControlOutput out_{};
};

inline sc::ReferenceCommand stop_command() {
  sc::ReferenceCommand c;
  c.mode = sc::ReferenceMode::kStop;
  c.valid = true;
  return c;
}

inline sc::ReferenceCommand velocity_command(double v_mps, double yaw_rate_radps = 0.0) {
  sc::ReferenceCommand c;
  c.mode = sc::ReferenceMode::kVelocity;
  c.forward_velocity_mps = v_mps;
  c.yaw_rate_radps = yaw_rate_radps;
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
