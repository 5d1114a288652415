#include "satyrr/hmi/loop/scripted_profile_yaml.hpp"

namespace satyrr::hmi {

ScriptedProfile parse_scripted_profile(config::ConfigSection s) {
  ScriptedProfile p;
  p.repeat = s.boolean("repeat", false);
  for (auto& pt : s.sections("points")) {
    ScriptPoint q;
    q.t_s = pt.required_number("t_s", config::Range::non_negative());
    q.forward_velocity_mps =
        pt.number("forward_velocity_mps", 0.0, config::Range::closed(-5.0, 5.0));
    q.yaw_rate_radps = pt.number("yaw_rate_radps", 0.0, config::Range::closed(-10.0, 10.0));
    if (!p.points.empty() && q.t_s <= p.points.back().t_s) {
      pt.fail("t_s", "must be later than the previous point's t_s");
    }
    pt.finish();
    p.points.push_back(q);
  }
  if (p.points.empty()) p.points.push_back({});
  s.finish();
  return p;
}

}  // namespace satyrr::hmi
