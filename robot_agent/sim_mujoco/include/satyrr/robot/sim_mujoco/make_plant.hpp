#pragma once
// The plant a SimConfig asks for (config.backend): AnalyticPlant or MujocoPlant.
//   sim::SimulatedRobot robot(sim_mujoco::make_plant(config), origin_mono_ns);
#include <memory>

#include "satyrr/robot/sim/plant.hpp"

namespace satyrr::robot::sim_mujoco {

// Throws std::invalid_argument when the plant's constructor does.
std::unique_ptr<sim::Plant> make_plant(const sim::SimConfig& config);

}  // namespace satyrr::robot::sim_mujoco
