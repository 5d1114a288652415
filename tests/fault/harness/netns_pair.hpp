#pragma once
// Two network namespaces, "hmi" and "robot", joined by a veth pair, addresses only inside
// them (10.77.0.1/24 and 10.77.0.2/24). Names carry the owner's PID
// (satyrr-fault-<pid>-hmi, veth sfh<pid>/sfr<pid>), so parallel runs never collide and a
// later run can remove what an interrupted one left (namespaces whose owner is gone).
// Teardown: the destructor; SIGINT/SIGTERM/SIGHUP (handler installed by the constructor
// kills the registered children and deletes the namespaces, then exits 128+sig); and, for
// SIGKILL (ctest timeout), the stale sweep of the next run. Deleting a namespace removes its
// veth end, nftables tables, qdiscs and NFQUEUE bindings with it.
#include <sys/types.h>

#include <optional>
#include <string>
#include <vector>

namespace satyrr::fault {

inline constexpr const char* kHmiAddress = "10.77.0.1";
inline constexpr const char* kRobotAddress = "10.77.0.2";
inline constexpr const char* kNetnsPrefix = "satyrr-fault-";

struct NetnsNames {
  std::string hmi_ns, robot_ns;  // namespaces
  std::string hmi_if, robot_if;  // veth ends (<= 15 characters)
};

NetnsNames netns_names_for(pid_t owner);
// The owner PID encoded in a namespace name of ours, nullopt for any other name.
std::optional<pid_t> netns_owner(const std::string& name);
// Names listed by `ip netns list` (first word of each line).
std::vector<std::string> parse_netns_list(const std::string& text);

class NetnsPair {
 public:
  NetnsPair();  // sweeps stale namespaces, then creates ours; throws with the failing command
  ~NetnsPair();
  NetnsPair(const NetnsPair&) = delete;
  NetnsPair& operator=(const NetnsPair&) = delete;
  const NetnsNames& names() const { return names_; }
  // Children (agents, delayers) to SIGKILL if a signal interrupts the run.
  static void register_child(pid_t pid);
  static void unregister_child(pid_t pid);
  // Removes namespaces of ours whose owner process no longer exists; returns their names.
  static std::vector<std::string> remove_stale();

 private:
  NetnsNames names_;
};

}  // namespace satyrr::fault
