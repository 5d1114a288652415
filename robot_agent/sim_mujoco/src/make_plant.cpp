#include "satyrr/robot/sim_mujoco/make_plant.hpp"

#include "satyrr/robot/sim/analytic_plant.hpp"
#include "satyrr/robot/sim_mujoco/mujoco_plant.hpp"

namespace satyrr::robot::sim_mujoco {

std::unique_ptr<sim::Plant> make_plant(const sim::SimConfig& config) {
  if (config.backend == sim::PlantBackend::kMujoco) return std::make_unique<MujocoPlant>(config);
  return std::make_unique<sim::AnalyticPlant>(config);
}

}  // namespace satyrr::robot::sim_mujoco
