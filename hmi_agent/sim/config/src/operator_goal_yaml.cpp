#include "satyrr/hmi_sim/operator_goal_yaml.hpp"

namespace satyrr::hmi_sim {

OperatorGoalConfig parse_operator_goal_config(config::ConfigSection s) {
  OperatorGoalConfig c;
  c.enabled = s.boolean("enabled", c.enabled);
  c.distance_m = s.number("distance_m", c.distance_m, config::Range::closed(-50.0, 50.0));
  c.cruise_speed_mps =
      s.number("cruise_speed_mps", c.cruise_speed_mps, config::Range::closed(0.05, 1.4));
  c.approach_gain_per_s =
      s.number("approach_gain_per_s", c.approach_gain_per_s, config::Range::closed(0.05, 10.0));
  c.speed_gain_per_s =
      s.number("speed_gain_per_s", c.speed_gain_per_s, config::Range::closed(0.05, 20.0));
  c.arrive_tolerance_m =
      s.number("arrive_tolerance_m", c.arrive_tolerance_m, config::Range::closed(0.0, 1.0));
  s.finish();
  return c;
}

}  // namespace satyrr::hmi_sim
