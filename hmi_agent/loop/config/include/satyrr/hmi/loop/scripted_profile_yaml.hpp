#pragma once
// The scripted command profile (scripted_profile.hpp) from YAML (the HMI config's `script:`).
#include "satyrr/common/config_reader.hpp"
#include "satyrr/hmi/loop/scripted_profile.hpp"

namespace satyrr::hmi {

ScriptedProfile parse_scripted_profile(config::ConfigSection s);

}  // namespace satyrr::hmi
