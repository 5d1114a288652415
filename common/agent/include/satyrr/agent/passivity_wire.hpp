#pragma once
// The PassivityPort topic (idl/PassivityPort.idl, wire minor 1) for both agents: one port's
// energies into the message, and the peer's message into the plain report the local port's
// observer takes (passivity::PassivityPort::on_remote). Loop thread; no allocation.
#include <satyrr_msgs/PassivityPort.h>

#include <cstdint>
#include <satyrr_msgs/wire.hpp>

#include "satyrr/common/passivity_port.hpp"

namespace satyrr::agent {

// What the local port needs of the peer's newest PassivityPort.
struct PeerPortReport {
  std::uint64_t session_id = 0;
  double energy_in_j = 0.0;
  bool valid = false;
  std::int64_t rx_mono_ns = 0;
};

struct PortSample {
  bool valid = false;
  double effort_n = 0.0;
  double flow_mps = 0.0;
  std::int64_t feedback_sample_stamp_realtime_ns = 0;  // HMI: the ForceFeedback rendered
  double feedback_scaled_n = 0.0;                      // HMI: gain x received estimate
};

// Fills everything but the header (stamped by the caller).
void fill_passivity_port(std::uint32_t side, const PortSample& s, const passivity::PortEnergies& e,
                         satyrr::wire::PassivityPort& m) noexcept;
PeerPortReport to_peer_report(const satyrr::wire::PassivityPort& m,
                              std::int64_t rx_mono_ns) noexcept;

}  // namespace satyrr::agent
