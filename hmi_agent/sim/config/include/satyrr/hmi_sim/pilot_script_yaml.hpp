#pragma once
// A pilot script file (`keyframes:`, see satyrr/hmi_sim/pilot_script.hpp) -> PilotScript.
#include <string>

#include "satyrr/common/config_reader.hpp"
#include "satyrr/hmi_sim/pilot_script.hpp"

namespace satyrr::hmi_sim {

PilotScript parse_pilot_script(config::ConfigSection s, double pivot_height_m);
PilotScript load_pilot_script(const std::string& path, double pivot_height_m);

}  // namespace satyrr::hmi_sim
