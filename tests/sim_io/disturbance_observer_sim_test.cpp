// The disturbance observer (control/disturbance_observer.hpp) in the closed loop with every
// device simulated at the frame level (label sim): the deployed controller and observer
// (deploy/config/robot_model.yaml: bandwidth 10 Hz), the robot on the plant through Mini
// Cheetah frames and VN-100 packets. The push acts on the body's CoM: L = h + com_above_hip
// = 0.22 + 0.08 = 0.30 m above the wheel axle, 0.36 m above the ground (wheel radius 0.06 m).
#include <gtest/gtest.h>

#include <cstdio>
#include <initializer_list>

#include "frame_level_loop.hpp"

using namespace satyrr::test;

namespace {

sio::SimBusConfig realistic_bus() {
  sio::SimBusConfig b;
  b.latency_s = 0.0002;
  b.imu.max_chunks = 4;
  return b;
}

// The plant off the controller's model: body mass and inertias, wheel friction (viscous and
// Coulomb) and actuation delay all scaled by `scale`.
DeployedConfigs mismatched(double scale) {
  DeployedConfigs c = deployed_configs();
  c.sim.mass_scale = scale;
  c.sim.inertia_scale = scale;
  c.sim.wheel_viscous_friction_nm_s_per_rad *= scale;
  c.sim.wheel_coulomb_friction_nm *= scale;
  c.sim.actuation_delay_s *= scale;
  return c;
}

struct PushResult {
  double worst_error_in_push_n = 0.0;  // max |F_hat - F| from 100 ms after onset to the end
  double first_within_s = -1.0;        // first time after onset |F_hat - F| <= 15 % of F
  double worst_after_n = 0.0;          // max |F_hat| from 200 ms after the push to 1.5 s after
  double at_100ms_n = 0.0;
  double mean_in_push_n = 0.0;  // mean F_hat from 100 ms after onset to the end
  bool fallen = false;
};

PushResult push(double force_n, double mass_scale) {
  FrameLevelLoop loop(mismatched(mass_scale), realistic_bus());
  loop.run(2.0, velocity(0.0));
  PushResult r;
  const double dt = loop.period_s();
  loop.robot().plant().set_external_body_force(force_n);
  int n_in = 0;
  for (double t = dt; t <= 0.5 + 1e-9; t += dt) {
    loop.step(velocity(0.0));
    const double err = loop.status().disturbance.body_force_n - force_n;
    if (r.first_within_s < 0.0 && std::abs(err) <= 0.15 * std::abs(force_n)) r.first_within_s = t;
    if (t >= 0.1 - 0.5 * dt) {
      r.worst_error_in_push_n = std::max(r.worst_error_in_push_n, std::abs(err));
      r.mean_in_push_n += loop.status().disturbance.body_force_n;
      ++n_in;
    }
    if (std::abs(t - 0.1) < 0.5 * dt) r.at_100ms_n = loop.status().disturbance.body_force_n;
  }
  r.mean_in_push_n /= n_in;
  loop.robot().plant().set_external_body_force(0.0);
  for (double t = dt; t <= 1.5; t += dt) {
    loop.step(velocity(0.0));
    if (t >= 0.2)
      r.worst_after_n = std::max(r.worst_after_n, std::abs(loop.status().disturbance.body_force_n));
  }
  r.fallen = loop.fallen();
  return r;
}

}  // namespace

// The push: 10 N for 0.5 s on the model's own plant: every estimate from 100 ms after
// the onset to the end within +-15 %, back below 1.5 N from 200 ms after. The plant off the
// model by +-10 % (mass, inertia, friction, delay) is reported too: the push is held by
// the lean (m_o g L sin th = F L), so a 10 % mass error is a 10 % error of the estimate;
// there the mean over the push is asserted within +-15 %.
TEST(DisturbanceObserverSim,
     when_10N_pushes_the_body_com_for_0p5s_expect_estimate_within_15pct_in_100ms_then_zero) {
  for (double f : {10.0, -10.0}) {
    for (double scale : {0.9, 1.0, 1.1}) {
      const PushResult r = push(f, scale);
      EXPECT_FALSE(r.fallen);
      EXPECT_GE(r.first_within_s, 0.0) << "push " << f << " N, plant x" << scale;
      EXPECT_LE(r.first_within_s, 0.1) << "push " << f << " N, plant x" << scale;
      if (scale == 1.0) {
        EXPECT_LE(r.worst_error_in_push_n, 0.15 * std::abs(f))
            << "push " << f << " N: an estimate outside +-15 % between 100 ms and 500 ms";
      }
      EXPECT_NEAR(r.mean_in_push_n, f, 0.15 * std::abs(f))
          << "push " << f << " N, plant x" << scale;
      EXPECT_LT(r.worst_after_n, 1.5)
          << "push " << f << " N, plant x" << scale << ": back to zero after the push";
      std::printf(
          "push %+.0f N, plant x%.1f: within 15 %% after %.0f ms, at 100 ms %.2f N, mean 0.1-0.5 s "
          "%.2f N, "
          "worst error 0.1-0.5 s %.2f N, worst |F| 0.2-1.5 s after %.2f N\n",
          f, scale, r.first_within_s * 1e3, r.at_100ms_n, r.mean_in_push_n, r.worst_error_in_push_n,
          r.worst_after_n);
    }
  }
}

TEST(DisturbanceObserverSim,
     when_at_rest_and_starting_to_1mps_with_plant_off_by_10pct_expect_estimate_below_3N) {
  for (double scale : {0.9, 1.0, 1.1}) {
    FrameLevelLoop loop(mismatched(scale), realistic_bus());
    loop.run(
        1.0,
        velocity(0.0));  // the start-up transient (the observer starts at the first IMU sample)
    double rest = 0.0;
    const int n_rest = static_cast<int>(std::lround(2.0 / loop.period_s()));
    for (int i = 0; i < n_rest; ++i) {
      loop.step(velocity(0.0));
      rest = std::max(rest, std::abs(loop.status().disturbance.body_force_n));
    }
    double start = 0.0;
    double max_xd = 0.0;
    const int n_start = static_cast<int>(std::lround(4.0 / loop.period_s()));
    for (int i = 0; i < n_start; ++i) {
      loop.step(velocity(1.0));
      start = std::max(start, std::abs(loop.status().disturbance.body_force_n));
      max_xd = std::max(max_xd, loop.robot().truth().xd_mps);
    }
    EXPECT_FALSE(loop.fallen());
    EXPECT_GT(max_xd, 0.95) << "the robot reached 1 m/s";
    EXPECT_LT(rest, 3.0) << "at rest, plant x" << scale;
    EXPECT_LT(start, 3.0) << "1 m/s start, plant x" << scale;
    std::printf(
        "plant x%.1f (mass, inertia, wheel friction, actuation delay): max |F_hat| at rest %.2f N, "
        "during the 1 m/s start %.2f N (top speed %.2f m/s)\n",
        scale, rest, start, max_xd);
  }
}
