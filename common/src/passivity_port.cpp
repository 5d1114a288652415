#include "satyrr/common/passivity_port.hpp"

#include <algorithm>
#include <cmath>

namespace satyrr::passivity {

void PassivityPort::on_remote(std::uint64_t remote_session_id, double remote_energy_in_j) noexcept {
  if (!std::isfinite(remote_energy_in_j)) return;
  if (!remote_seen_ || remote_session_id != remote_session_) {
    remote_seen_ = true;
    remote_session_ = remote_session_id;
    remote_base_j_ = remote_energy_in_j;
  }
  // Cumulative on the other side: never decreases; a smaller value (reordered sample) is ignored.
  e_.remote_energy_in_j = std::max(e_.remote_energy_in_j, remote_energy_in_j - remote_base_j_);
  e_.observed_energy_j = e_.remote_energy_in_j - e_.energy_out_j;
}

PortStep PassivityPort::step(double effort, double flow, bool output_is_effort,
                             double dt_s) noexcept {
  PortStep r;
  if (!std::isfinite(effort) || !std::isfinite(flow) || !std::isfinite(dt_s) || dt_s <= 0.0) {
    r.output = 0.0;
    r.scale = 0.0;
    return r;
  }
  const double s = static_cast<double>(static_cast<int>(cfg_.sign));
  const double p_in = s * effort * flow;
  r.output = output_is_effort ? effort : flow;
  if (p_in >= 0.0) {
    e_.energy_in_j += p_in * dt_s;
    r.power_in_w = p_in;
  } else {
    const double out_j = -p_in * dt_s;
    const double available_j = e_.remote_energy_in_j - e_.energy_out_j + cfg_.tolerance_j;
    double k = 1.0;
    if (cfg_.control && out_j > available_j) k = std::clamp(available_j / out_j, 0.0, 1.0);
    r.scale = k;
    r.output *= k;
    r.dissipating = k < 1.0;
    r.power_in_w = p_in * k;
    e_.energy_out_j += k * out_j;
    e_.dissipated_j += (1.0 - k) * out_j;
  }
  e_.observed_energy_j = e_.remote_energy_in_j - e_.energy_out_j;
  return r;
}

void PassivityPort::reset() noexcept {
  e_ = PortEnergies{};
  remote_seen_ = false;
  remote_session_ = 0;
  remote_base_j_ = 0.0;
}

}  // namespace satyrr::passivity
