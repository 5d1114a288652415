#include "satyrr/hmi/hmi_config_yaml.hpp"

#include "satyrr/common/config_table_reader.hpp"

namespace satyrr::hmi {

HmiConfig parse_hmi_config(config::ConfigSection& top, const PilotProfile& pilot) {
  HmiConfig c;
  c.plate = parse_force_plate(top.section("force_plate"));
  c.torso = parse_torso_geometry(top.section("torso"));
  config::read_fields(top, c);  // actuators (the caller finishes top)
  c.force_feedback = parse_force_feedback(top.section("force_feedback"));
  c.pilot = pilot;
  return config::validated(top, c);
}

}  // namespace satyrr::hmi
