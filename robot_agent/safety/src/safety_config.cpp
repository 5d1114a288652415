#include "satyrr/robot/safety/safety_config.hpp"

#include "satyrr/common/field_check.hpp"

namespace satyrr::robot::safety {

void check_rules(const SafetyConfig& c, const fields::RuleCheck& r) {
  r.require(c.recover_loss_percent < c.degrade_loss_percent, "recover_loss_percent",
            "must be below degrade_loss_percent (hysteresis)");
  r.require(c.recover_latency_p99_ms < c.degrade_latency_p99_ms, "recover_latency_p99_ms",
            "must be below degrade_latency_p99_ms (hysteresis)");
  r.require(c.degraded_speed_cap_mps < c.command_limits.forward_velocity_mps,
            "degraded_speed_cap_mps", "must be below command_limits.forward_velocity_mps");
  r.require(c.command_stale_s < c.session_timeout_s, "session_timeout_s",
            "must exceed command_stale_s (safe-stop before control passes)");
  r.require(c.arm.max_forward_velocity_mps <= c.standstill_speed_mps * 10.0 &&
                c.arm.max_forward_velocity_mps < c.command_limits.forward_velocity_mps,
            "arm", "max_forward_velocity_mps must be near zero (<= 10x standstill_speed_mps)");
}

void SafetyConfig::validate() const { fields::validate_fields(*this, FieldCheck("safety")); }

}  // namespace satyrr::robot::safety
