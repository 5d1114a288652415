#include "satyrr/peers/peer_table.hpp"

namespace satyrr::peers {

bool PeerTable::on_hello(const PeerHello& h) {
  if (h.session_id == 0 || h.session_id == own_session_id_) return false;
  const bool compatible = compatible_major(own_major_, h.protocol_major);
  for (std::size_t i = 0; i < count_; ++i) {
    Peer& p = peers_[i];
    if (p.hello.session_id != h.session_id) continue;
    const bool changed = !p.alive || p.compatible != compatible || p.hello.role != h.role ||
                         p.hello.protocol_major != h.protocol_major ||
                         p.hello.protocol_minor != h.protocol_minor ||
                         p.hello.software_version != h.software_version;
    p.hello = h;
    p.compatible = compatible;
    p.alive = true;
    return changed;
  }
  if (count_ == kMaxPeers) {
    ++dropped_;
    return false;
  }
  peers_[count_++] = Peer{h, compatible, true};
  return true;
}

bool PeerTable::on_gone(std::uint64_t session_id) noexcept {
  for (std::size_t i = 0; i < count_; ++i) {
    Peer& p = peers_[i];
    if (p.hello.session_id == session_id && p.alive) {
      p.alive = false;
      return true;
    }
  }
  return false;
}

bool PeerTable::only_incompatible(std::string_view role) const noexcept {
  bool any = false;
  for (std::size_t i = 0; i < count_; ++i) {
    const Peer& p = peers_[i];
    if (!p.alive || p.hello.role != role) continue;
    if (p.compatible) return false;
    any = true;
  }
  return any;
}

std::string protocol_name(std::uint32_t major, std::uint32_t minor) {
  // Appended, not "v" + std::string&&: GCC 12 at -O3 warns a false -Wrestrict on the
  // latter (GCC PR 105651), which the Release tree's -Werror would turn into an error.
  std::string s("v");
  s += std::to_string(major);
  s += '.';
  s += std::to_string(minor);
  return s;
}

std::string format_incompatible(const PeerTable& t) {
  std::string s;
  for (std::size_t i = 0; i < t.count(); ++i) {
    const Peer& p = t.peer(i);
    if (!p.alive || p.compatible) continue;
    if (!s.empty()) s += ", ";
    s += "peer " + (p.hello.role.empty() ? std::string("?") : p.hello.role) + " v" +
         std::to_string(p.hello.protocol_major) + " INCOMPATIBLE";
  }
  return s;
}

}  // namespace satyrr::peers
