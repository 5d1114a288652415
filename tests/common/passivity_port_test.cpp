// The two-port passivity network's port (common/passivity_port.hpp) and the publish pacer:
// energy bookkeeping, dissipation only when the observed energy would go negative.
#include "satyrr/common/passivity_port.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <deque>

#include "satyrr/common/publish_pacer.hpp"

namespace sp = satyrr::passivity;

namespace {
sp::PortConfig hmi(bool control = true) { return {sp::PortSign::kHmi, control, 0.0}; }
sp::PortConfig robot(bool control = true) { return {sp::PortSign::kRobot, control, 0.0}; }
}  // namespace

TEST(PassivityPort, energy_entering_is_booked_as_input_and_never_modified) {
  sp::PassivityPort p(hmi());
  // HMI: the operator moves against the rendered force (force +10 N, command -0.5 m/s).
  for (int i = 0; i < 1000; ++i) {
    const sp::PortStep s = p.step(10.0, -0.5, true, 0.001);
    EXPECT_EQ(s.output, 10.0);
    EXPECT_EQ(s.scale, 1.0);
  }
  EXPECT_NEAR(p.energies().energy_in_j, 5.0, 1e-9);
  EXPECT_EQ(p.energies().energy_out_j, 0.0);
  EXPECT_EQ(p.energies().dissipated_j, 0.0);
}

TEST(PassivityPort, an_outflow_within_the_remote_input_passes_and_is_booked_as_output) {
  sp::PassivityPort p(hmi());
  p.on_remote(7, 100.0);  // the base of the robot's session
  p.on_remote(7, 102.0);  // 2 J entered at the robot port since
  for (int i = 0; i < 1000; ++i) EXPECT_EQ(p.step(10.0, 0.1, true, 0.001).output, 10.0);  // 1 J out
  EXPECT_NEAR(p.energies().energy_out_j, 1.0, 1e-9);
  EXPECT_NEAR(p.energies().observed_energy_j, 1.0, 1e-9);
  EXPECT_EQ(p.energies().dissipated_j, 0.0);
}

TEST(PassivityPort, an_outflow_beyond_the_remote_input_is_scaled_so_observed_energy_stays_zero) {
  sp::PassivityPort p(hmi());
  p.on_remote(7, 0.0);
  p.on_remote(7, 0.5);
  double last = 0.0;
  for (int i = 0; i < 2000; ++i) {
    const sp::PortStep s = p.step(10.0, 0.1, true, 0.001);  // 1 mJ per step would leave
    EXPECT_GE(p.energies().observed_energy_j, -1e-12);
    last = s.output;
  }
  EXPECT_NEAR(p.energies().energy_out_j, 0.5, 1e-9) << "exactly what entered on the other side";
  EXPECT_NEAR(p.energies().dissipated_j, 1.5, 1e-9);
  EXPECT_EQ(last, 0.0) << "the budget is spent: no more outflow";
  // New input on the other side: output again, up to it.
  p.on_remote(7, 0.6);
  EXPECT_NEAR(p.step(10.0, 0.1, true, 0.001).output, 10.0, 1e-9);
}

TEST(PassivityPort, observe_only_lets_observed_energy_go_negative) {
  sp::PassivityPort p(hmi(false));
  p.on_remote(1, 0.0);
  for (int i = 0; i < 1000; ++i) EXPECT_EQ(p.step(10.0, 0.1, true, 0.001).output, 10.0);
  EXPECT_NEAR(p.energies().observed_energy_j, -1.0, 1e-9);
  EXPECT_EQ(p.energies().dissipated_j, 0.0);
}

TEST(PassivityPort, a_new_remote_session_starts_its_budget_from_zero) {
  sp::PassivityPort p(hmi());
  p.on_remote(1, 0.0);
  p.on_remote(1, 5.0);
  EXPECT_NEAR(p.energies().remote_energy_in_j, 5.0, 1e-12);
  p.on_remote(1, 4.0);  // reordered: cumulative never decreases
  EXPECT_NEAR(p.energies().remote_energy_in_j, 5.0, 1e-12);
  p.reset();
  p.on_remote(2, 50.0);  // a restarted peer: its first sample is the base
  EXPECT_EQ(p.energies().remote_energy_in_j, 0.0);
}

TEST(PassivityPort, robot_port_scales_its_flow_and_books_power_with_its_sign) {
  sp::PassivityPort p(robot());
  // The environment pushes along the motion: input.
  EXPECT_EQ(p.step(10.0, 0.2, false, 0.01).output, 0.2);
  EXPECT_NEAR(p.energies().energy_in_j, 0.02, 1e-12);
  // Moving against the push with nothing from the HMI: the flow is cut.
  p.on_remote(3, 0.0);
  const sp::PortStep s = p.step(10.0, -0.2, false, 0.01);
  EXPECT_EQ(s.output, 0.0);
  EXPECT_TRUE(s.dissipating);
}

TEST(PassivityPort, non_finite_inputs_zero_the_output_and_book_nothing) {
  sp::PassivityPort p(hmi());
  EXPECT_EQ(p.step(NAN, 1.0, true, 0.001).output, 0.0);
  EXPECT_EQ(p.energies().energy_in_j, 0.0);
}

// A delayed lossless channel (round trip 100 ms), HMI port controlled, with an operator that
// yields to the force (moves along it): observed energy never below 0 at the HMI port.
TEST(PassivityPort,
     across_a_delayed_channel_the_controlled_hmi_port_keeps_observed_energy_non_negative) {
  sp::PassivityPort h(hmi()), r(robot(false));
  std::deque<double> to_hmi(50, 0.0);    // the robot's E_in reports, 50 ms at 1 kHz
  std::deque<double> to_robot(50, 0.0);  // the velocity command, 50 ms
  double v_cmd = 0.0;
  for (int i = 0; i < 5000; ++i) {
    const double t = i * 0.001;
    const double push = 10.0 * std::sin(2.0 * M_PI * 1.0 * t);
    r.step(push, to_robot.front(), false, 0.001);
    to_hmi.push_back(r.energies().energy_in_j);
    to_hmi.pop_front();
    h.on_remote(9, to_hmi.front());
    const sp::PortStep s = h.step(3.0 * push, v_cmd, true, 0.001);
    v_cmd = 0.02 * s.output;  // yields: moves along the force
    to_robot.push_back(v_cmd);
    to_robot.pop_front();
    EXPECT_GE(h.energies().observed_energy_j, -1e-9) << "t " << t;
  }
  EXPECT_GT(h.energies().dissipated_j, 0.0)
      << "gain 3 with a yielding operator: the controller had to act";
}

TEST(PublishPacer, a_250Hz_stream_from_an_833Hz_loop_goes_out_250_times_a_second) {
  satyrr::PublishPacer pacer(250.0);
  int n = 0;
  for (int i = 0; i < 833; ++i) n += pacer.due(static_cast<std::int64_t>(i) * 1'200'480) ? 1 : 0;
  EXPECT_NEAR(n, 250, 1);
  satyrr::PublishPacer off(0.0);
  EXPECT_FALSE(off.due(0));
}
