#pragma once
// The peers an agent has seen announce themselves on the hello topic (idl/Hello.idl), and
// whether each speaks this agent's wire protocol: same protocol major = compatible (the
// major is part of every versioned type's name, so peers of another major never exchange a
// sample). Pure and single-threaded: the caller serialises access (the hello exchange holds
// it under a lock, outside any loop step). Bounded: at most kMaxPeers are kept, further
// ones are counted in dropped().
#include <array>
#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>

namespace satyrr::peers {

// Roles as the agents announce them.
inline constexpr std::string_view kRoleRobot = "robot";
inline constexpr std::string_view kRoleHmi = "hmi";

// One hello as received (the agent's session id is the topic's key).
struct PeerHello {
  std::uint64_t session_id = 0;
  std::string role;
  std::uint32_t protocol_major = 0;
  std::uint32_t protocol_minor = 0;
  std::string software_version;
};

struct Peer {
  PeerHello hello;
  bool compatible = false;  // hello.protocol_major == our major
  bool alive = false;       // its hello writer is still there
};

constexpr bool compatible_major(std::uint32_t ours, std::uint32_t theirs) noexcept {
  return ours == theirs;
}

class PeerTable {
 public:
  static constexpr std::size_t kMaxPeers = 16;

  // `own_session_id`: this agent's own hello (also read back from the topic) is ignored.
  PeerTable(std::uint32_t own_major, std::uint64_t own_session_id) noexcept
      : own_major_(own_major), own_session_id_(own_session_id) {}

  // A hello arrived. Returns true when the table changed (a new peer, or a known one
  // announced different values or came back). Session id 0 is no session: ignored.
  bool on_hello(const PeerHello& h);
  // The peer of `session_id` is gone (its writer left). Returns true when it was alive.
  bool on_gone(std::uint64_t session_id) noexcept;

  // Peers in the order first seen (alive or not), count() of them.
  const Peer& peer(std::size_t i) const noexcept { return peers_[i]; }
  std::size_t count() const noexcept { return count_; }
  std::size_t dropped() const noexcept { return dropped_; }

  // At least one peer of `role` is alive and none of the alive ones is compatible: the
  // robot refuses to arm while this holds for the HMIs. False when no peer of the role
  // announced itself at all (a client without a hello, e.g. tests/interop's, is no evidence).
  bool only_incompatible(std::string_view role) const noexcept;
  std::uint32_t own_major() const noexcept { return own_major_; }

 private:
  std::uint32_t own_major_;
  std::uint64_t own_session_id_;
  std::array<Peer, kMaxPeers> peers_{};
  std::size_t count_ = 0;
  std::size_t dropped_ = 0;
};

// "v2.0"
std::string protocol_name(std::uint32_t major, std::uint32_t minor);
// The status line's part for the incompatible alive peers, e.g. "peer hmi v2 INCOMPATIBLE"
// (several joined by ", "); empty when there is none.
std::string format_incompatible(const PeerTable& t);

}  // namespace satyrr::peers
