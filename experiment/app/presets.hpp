#pragma once
// The named experiments (paper Sec. IV) as lists of combinations, and single combinations
// from flags. A combination is run `runs` times with seeds base_seed + 1000 k + attempt.
#include <string>
#include <vector>

#include "satyrr/experiment/experiment_run.hpp"
#include "satyrr/experiment/harness_config.hpp"

namespace satyrr::experiment {

struct Combination {
  RunSpec spec;  // seed and run set per attempt
};

struct PresetOptions {
  std::string course = "straight";   // straight | cone
  std::string input = "hmi";         // hmi | joystick
  std::string mapping = "velocity";  // velocity | acceleration
  std::string pilot = "a";           // a | b
  double gain_scale = 1.0;
};

// "paper-exp1": pilot A, {HMI, joystick} x {velocity, acceleration} x {straight, cone};
// "paper-exp2": pilot B (velocity mapping, HMI), fixed gains and +10/25/35 %, both courses.
// Throws std::invalid_argument on an unknown name.
std::vector<Combination> preset_combinations(const std::string& name, const HarnessConfig& h);
// One combination from the flags.
Combination single_combination(const PresetOptions& o, const HarnessConfig& h);

}  // namespace satyrr::experiment
