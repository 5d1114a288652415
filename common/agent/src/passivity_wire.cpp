#include "satyrr/agent/passivity_wire.hpp"

namespace satyrr::agent {

void fill_passivity_port(std::uint32_t side, const PortSample& s, const passivity::PortEnergies& e,
                         satyrr::wire::PassivityPort& m) noexcept {
  m.side(side);
  m.valid(s.valid);
  m.effort_n(s.effort_n);
  m.flow_mps(s.flow_mps);
  m.energy_in_j(e.energy_in_j);
  m.energy_out_j(e.energy_out_j);
  m.dissipated_j(e.dissipated_j);
  m.observed_energy_j(e.observed_energy_j);
  m.feedback_sample_stamp_realtime_ns(s.feedback_sample_stamp_realtime_ns);
  m.feedback_scaled_n(s.feedback_scaled_n);
}

PeerPortReport to_peer_report(const satyrr::wire::PassivityPort& m,
                              std::int64_t rx_mono_ns) noexcept {
  PeerPortReport r;
  r.session_id = m.header().session_id();
  r.energy_in_j = m.energy_in_j();
  r.valid = m.valid();
  r.rx_mono_ns = rx_mono_ns;
  return r;
}

}  // namespace satyrr::agent
