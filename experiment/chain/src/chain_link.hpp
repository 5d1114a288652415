#pragma once
// The link between the two sides: one TransportModel (delay, jitter, loss) per stream, each
// with its own seed, carrying CDR bytes.
#include <cstdint>

#include "run_seeds.hpp"
#include "satyrr/experiment/transport_model.hpp"

namespace satyrr::experiment {

struct ChainLink {
  ChainLink(const TransportParams& p, std::uint64_t run_seed)
      : commands(p, command_link_seed(run_seed)),
        operator_controls(p, operator_link_seed(run_seed)),
        states(p, state_link_seed(run_seed)) {}

  TransportModel commands;           // HMI -> robot: TeleopCommand
  TransportModel operator_controls;  // HMI -> robot: OperatorControl
  TransportModel states;             // robot -> HMI: RobotState
};

}  // namespace satyrr::experiment
