#include "satyrr/robot_sim_io/sim_bus_config.hpp"

#include "satyrr/common/field_check.hpp"

namespace satyrr::robot_sim_io {

void check_rules(const SimBusConfig& c, const fields::RuleCheck& r) {
  r.require(c.firmware_timeout_s == 0.0 || c.firmware_timeout_s > 2.0 * c.latency_s,
            "firmware_timeout_s", "must exceed a command-reply round trip (2 x latency_s) or be 0");
}

void SimBusConfig::validate() const { fields::validate_fields(*this, FieldCheck("sim_bus")); }

}  // namespace satyrr::robot_sim_io
