#include "satyrr/hmi/loop/scripted_profile.hpp"

#include <cmath>

namespace satyrr::hmi {

ScriptOutput evaluate(const ScriptedProfile& p, double t_s) {
  if (p.points.empty()) return {};
  const double end = p.points.back().t_s;
  if (p.repeat && end > 0.0 && t_s > end) t_s = std::fmod(t_s, end);
  if (t_s <= p.points.front().t_s)
    return {p.points.front().forward_velocity_mps, p.points.front().yaw_rate_radps};
  for (std::size_t i = 1; i < p.points.size(); ++i) {
    const ScriptPoint& a = p.points[i - 1];
    const ScriptPoint& b = p.points[i];
    if (t_s <= b.t_s) {
      const double w = (t_s - a.t_s) / (b.t_s - a.t_s);
      return {a.forward_velocity_mps + w * (b.forward_velocity_mps - a.forward_velocity_mps),
              a.yaw_rate_radps + w * (b.yaw_rate_radps - a.yaw_rate_radps)};
    }
  }
  return {p.points.back().forward_velocity_mps, p.points.back().yaw_rate_radps};
}

}  // namespace satyrr::hmi
