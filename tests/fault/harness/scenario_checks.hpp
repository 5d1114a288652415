#pragma once
// The assertions of issue 8 on one scenario's result (pure): processes, traffic through the
// veth, monitor loss vs wire loss per direction, added one-way delay / RTT vs the injected
// delay, the supervisor's outcome and the balance. A check whose input the agents do not yet
// report is `not_available` and counts as a failure, never as a pass.
#include <string>
#include <vector>

#include "scenario.hpp"

namespace satyrr::fault {

struct Check {
  std::string name;
  bool passed = false;
  bool not_available = false;
  std::string detail;
};

// Tolerance of the loss comparison: max(0.5 percentage points, 15 % of the wire value).
double loss_tolerance_pp(double wire_percent);
// Tolerance of the delay comparison: max(1 ms, 20 % of the injected delay).
double delay_tolerance_ms(double injected_ms);

// `baseline` is the no-fault scenario's result (its one-way p50 and RTT p50 are subtracted),
// nullptr when it did not run.
std::vector<Check> check_scenario(const Scenario& s, const ScenarioResult& r,
                                  const ScenarioResult* baseline);

// A loop of either agent that woke this late (SCHED_FIFO 80, so only the host can hold it
// off: another real-time process, the hypervisor) starves the robot of commands longer than
// safety.command_stale_s on its own; such a run says nothing about the injected fault.
constexpr double kHostStallMs = 50.0;
// "hmi loop woke 102.0 ms late" when either agent's loop.lateness_us_max reached
// kHostStallMs, else empty (also when a summary is missing: that run fails on its own).
std::string host_stall(const ScenarioResult& r);

}  // namespace satyrr::fault
