#pragma once
// Shipped configuration for HMI tests: deploy/config/hmi_devices.yaml + a pilot profile.
#include <string>

#include "satyrr/hmi/hmi_config_yaml.hpp"

inline satyrr::hmi::HmiConfig shipped_hmi_config(const std::string& pilot = "pilot_b") {
  auto top =
      satyrr::config::ConfigSection::load_file(SATYRR_SOURCE_DIR "/deploy/config/hmi_devices.yaml");
  const auto profile =
      satyrr::hmi::load_pilot_profile(SATYRR_SOURCE_DIR "/deploy/config/pilots/" + pilot + ".yaml");
  return satyrr::hmi::parse_hmi_config(top, profile);
}
