#pragma once
// One row of the run's trace from the chain after a robot step.
#include "chain_sample.hpp"
#include "satyrr/experiment/experiment_run.hpp"

namespace satyrr::experiment {

// `truth`: s.plant's state; (odo_x_m, odo_y_m): the wheel odometry integrated so far.
TraceRow trace_row(double run_t_s, const ChainSample& s, const robot::sim::PlantState& truth,
                   double odo_x_m, double odo_y_m) noexcept;

}  // namespace satyrr::experiment
