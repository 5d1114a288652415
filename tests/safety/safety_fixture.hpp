#pragma once
// Drives a SafetySupervisor at the 833 Hz loop period with synthetic inputs.
#include <gtest/gtest.h>

#include <cmath>
#include <memory>

#include "satyrr/robot/safety/safety_supervisor.hpp"

namespace satyrr::robot::safety::test {

constexpr std::int64_t kStepNs = 1'200'000;  // 833 Hz
constexpr std::uint64_t kSessionA = 0xA11CE;
constexpr std::uint64_t kSessionB = 0xB0B;

class SupervisorTest : public ::testing::Test {
 protected:
  void SetUp() override {
    // The simulated robot's start (balance_start: automatic); the enable tests set their own.
    cfg.balance_start = BalanceStart::kAutomatic;
    in = SafetyInput{};
    out = SafetyOutput{};
    streaming = false;
    session = 0;
    in.now_mono_ns = 1'000'000'000;
    in.devices.imu_age_s = 0.002;
    in.controller.ready = true;
    in.link.loss_valid = true;
    in.link.loss_percent_window = 0.0;
    in.link.latency_valid = true;
    in.link.latency_p99_ms = 5.0;
    make();
  }
  void make(EstopLatch restored = {}, bool corrupt = false) {
    sup = std::make_unique<SafetySupervisor>(cfg, restored, corrupt);
  }
  // One loop step. While streaming, a new command arrives every step (age 0.5 ms) and,
  // while checking_in, the session's OperatorControl every checkin_period_ns (the HMI's
  // e-stop check-in); otherwise the last command ages.
  void tick() {
    in.now_mono_ns += kStepNs;
    if (streaming) {
      in.command.present = true;
      in.command.age_s = 0.0005;
      in.command.session_id = session;
      ++in.command.seq;
      if (checking_in && (in.op.checkin_session_id != session ||
                          in.now_mono_ns - in.op.checkin_rx_mono_ns >= checkin_period_ns)) {
        in.op.checkin_present = true;
        in.op.checkin_session_id = session;
        in.op.checkin_rx_mono_ns = in.now_mono_ns;
      }
    } else if (in.command.present) {
      in.command.age_s += static_cast<double>(kStepNs) * 1e-9;
    }
    sup->step(in, out);
    if (out.state != prev_state) ++observed_transitions;
    prev_state = out.state;
  }
  void run_for(double s) {
    const auto n = static_cast<int>(s / (static_cast<double>(kStepNs) * 1e-9) + 0.5);
    for (int i = 0; i < n; ++i) tick();
  }
  // Runs steps until `pred` holds or `max_s` elapsed; returns the time it took.
  template <class Pred>
  double run_until(Pred pred, double max_s) {
    double t = 0.0;
    while (!pred() && t < max_s) {
      tick();
      t += static_cast<double>(kStepNs) * 1e-9;
    }
    return t;
  }
  void start_stream(std::uint64_t id) {
    streaming = true;
    session = id;
    in.command.setpoint.mode = TeleopMode::kVelocity;
    in.command.setpoint.forward_velocity_mps = 0.0;
    in.command.setpoint.arm_request = false;
  }
  void stop_stream() { streaming = false; }
  // Release then press arm (a rising edge) with the stream of session `id`.
  void arm_edge() {
    in.command.setpoint.arm_request = false;
    tick();
    in.command.setpoint.arm_request = true;
    tick();
  }
  void to_teleoperated(std::uint64_t id = kSessionA) {
    tick();
    ASSERT_EQ(out.state, SafetyState::kBalancing) << to_string(out.reason);
    start_stream(id);
    arm_edge();
    ASSERT_EQ(out.state, SafetyState::kTeleoperated) << to_string(out.reason);
    in.command.setpoint.arm_request = false;
  }

  SafetyConfig cfg;
  std::unique_ptr<SafetySupervisor> sup;
  SafetyInput in;
  SafetyOutput out;
  bool streaming = false;
  bool checking_in = true;
  std::int64_t checkin_period_ns = 50'000'000;  // the HMI's operator.checkin_period_s
  std::uint64_t session = 0;
  SafetyState prev_state = SafetyState::kIdle;
  int observed_transitions = 0;
};

}  // namespace satyrr::robot::safety::test
