#include "satyrr/link/link_monitor_config.hpp"

#include <bit>
#include <string>

#include "satyrr/common/field_check.hpp"

namespace satyrr::link {

void check_rules(const LinkMonitorConfig& c, const fields::RuleCheck& r) {
  r.require(std::has_single_bit(c.replay_window), "replay_window",
            "must be a power of two (got " + std::to_string(c.replay_window) + ")");
  r.require(c.publish_period_s <= c.window_s, "publish_period_s",
            "must not exceed window_s (" + std::to_string(c.window_s) + " s)");
}

void LinkMonitorConfig::validate() const { fields::validate_fields(*this, FieldCheck("link")); }

}  // namespace satyrr::link
