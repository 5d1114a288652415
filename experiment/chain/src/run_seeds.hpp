#pragma once
// Every random stream of one run, drawn from the run's seed, in one place (the plant's own
// noise takes the seed itself; the pilot's variation: vary_for_run(pilot, seed)).
#include <cstdint>

namespace satyrr::experiment {

constexpr std::uint64_t can_bus_seed(std::uint64_t run_seed) noexcept { return run_seed + 1; }
constexpr std::uint64_t command_link_seed(std::uint64_t run_seed) noexcept {
  return run_seed * 3 + 11;
}
constexpr std::uint64_t operator_link_seed(std::uint64_t run_seed) noexcept {
  return run_seed * 3 + 12;
}
constexpr std::uint64_t state_link_seed(std::uint64_t run_seed) noexcept {
  return run_seed * 3 + 13;
}
constexpr std::uint64_t pilot_model_seed(std::uint64_t run_seed) noexcept {
  return run_seed * 7 + 5;
}

}  // namespace satyrr::experiment
