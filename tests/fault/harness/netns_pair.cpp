#include "netns_pair.hpp"

#include <sys/wait.h>
#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <chrono>
#include <csignal>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <sstream>
#include <stdexcept>
#include <thread>

#include "command.hpp"

namespace satyrr::fault {
namespace {

// Everything the signal handler touches: fixed storage, no allocation.
constexpr int kMaxChildren = 16;
std::atomic<pid_t> g_children[kMaxChildren];
char g_ip_path[256];
char g_ns[2][64];
std::atomic<bool> g_armed{false};

void delete_ns_from_handler(const char* ns) {
  const pid_t pid = fork();
  if (pid == 0) {
    char a0[] = "ip", a1[] = "netns", a2[] = "delete";
    char* argv[] = {a0, a1, a2, const_cast<char*>(ns), nullptr};
    char* envp[] = {nullptr};
    execve(g_ip_path, argv, envp);
    _exit(127);
  }
  if (pid > 0) {
    int st = 0;
    waitpid(pid, &st, 0);
  }
}

void on_fatal_signal(int sig) {
  for (auto& c : g_children) {
    const pid_t p = c.load();
    if (p > 0) kill(p, SIGKILL);
  }
  if (g_armed.load()) {
    for (auto& ns : g_ns) delete_ns_from_handler(ns);
  }
  signal(sig, SIG_DFL);
  raise(sig);
}

}  // namespace

NetnsNames netns_names_for(pid_t owner) {
  const std::string id = std::to_string(owner);
  return {std::string(kNetnsPrefix) + id + "-hmi", std::string(kNetnsPrefix) + id + "-robot",
          "sfh" + id, "sfr" + id};
}

std::optional<pid_t> netns_owner(const std::string& name) {
  const std::string prefix = kNetnsPrefix;
  if (name.rfind(prefix, 0) != 0) return std::nullopt;
  const std::string rest = name.substr(prefix.size());
  const auto dash = rest.find('-');
  if (dash == std::string::npos || dash == 0) return std::nullopt;
  const std::string id = rest.substr(0, dash);
  const std::string role = rest.substr(dash + 1);
  if (role != "hmi" && role != "robot") return std::nullopt;
  if (id.find_first_not_of("0123456789") != std::string::npos || id.size() > 9) return std::nullopt;
  return static_cast<pid_t>(std::stol(id));
}

std::vector<std::string> parse_netns_list(const std::string& text) {
  std::vector<std::string> names;
  std::istringstream in(text);
  std::string line;
  while (std::getline(in, line)) {
    std::istringstream words(line);
    std::string first;
    if (words >> first) names.push_back(first);
  }
  return names;
}

std::vector<std::string> NetnsPair::remove_stale() {
  std::vector<std::string> removed;
  for (const auto& name : parse_netns_list(run_command({"ip", "netns", "list"}).output)) {
    const auto owner = netns_owner(name);
    if (!owner) continue;
    if (kill(*owner, 0) == 0 || errno == EPERM) continue;  // its owner still runs
    if (run_command({"ip", "netns", "delete", name}).status == 0) removed.push_back(name);
  }
  return removed;
}

NetnsPair::NetnsPair() : names_(netns_names_for(getpid())) {
  remove_stale();
  const std::string ip = ip_program();
  std::snprintf(g_ip_path, sizeof g_ip_path, "%s", ip.c_str());
  std::snprintf(g_ns[0], sizeof g_ns[0], "%s", names_.hmi_ns.c_str());
  std::snprintf(g_ns[1], sizeof g_ns[1], "%s", names_.robot_ns.c_str());
  // Our own leftovers (same PID reused after a SIGKILL is unlikely, but cheap to handle).
  run_command({"ip", "netns", "delete", names_.hmi_ns});
  run_command({"ip", "netns", "delete", names_.robot_ns});
  g_armed = true;
  for (int sig : {SIGINT, SIGTERM, SIGHUP}) std::signal(sig, on_fatal_signal);
  try {
    run_checked({"ip", "netns", "add", names_.hmi_ns});
    run_checked({"ip", "netns", "add", names_.robot_ns});
    run_checked({"ip", "link", "add", names_.hmi_if, "netns", names_.hmi_ns, "type", "veth", "peer",
                 "name", names_.robot_if, "netns", names_.robot_ns});
    run_checked(in_netns(names_.hmi_ns, {"ip", "addr", "add", std::string(kHmiAddress) + "/24",
                                         "dev", names_.hmi_if}));
    run_checked(in_netns(names_.robot_ns, {"ip", "addr", "add", std::string(kRobotAddress) + "/24",
                                           "dev", names_.robot_if}));
    for (const auto* ns : {&names_.hmi_ns, &names_.robot_ns})
      run_checked(in_netns(*ns, {"ip", "link", "set", "lo", "up"}));
    run_checked(in_netns(names_.hmi_ns, {"ip", "link", "set", names_.hmi_if, "up"}));
    run_checked(in_netns(names_.robot_ns, {"ip", "link", "set", names_.robot_if, "up"}));
    // Fast DDS lists the interfaces once at start: an agent started before the veth is
    // operational never uses it (seen here: the first run after creation never discovered).
    const auto until = std::chrono::steady_clock::now() + std::chrono::seconds(5);
    for (;;) {
      const std::string h =
          run_command(in_netns(names_.hmi_ns, {"ip", "-o", "link", "show", names_.hmi_if})).output;
      const std::string r =
          run_command(in_netns(names_.robot_ns, {"ip", "-o", "link", "show", names_.robot_if}))
              .output;
      if (h.find("LOWER_UP") != std::string::npos && r.find("LOWER_UP") != std::string::npos) break;
      if (std::chrono::steady_clock::now() > until)
        throw std::runtime_error("veth pair never came up: " + h + r);
      std::this_thread::sleep_for(std::chrono::milliseconds(20));
    }
  } catch (...) {
    run_command({"ip", "netns", "delete", names_.hmi_ns});
    run_command({"ip", "netns", "delete", names_.robot_ns});
    g_armed = false;
    throw;
  }
}

NetnsPair::~NetnsPair() {
  g_armed = false;
  run_command({"ip", "netns", "delete", names_.hmi_ns});
  run_command({"ip", "netns", "delete", names_.robot_ns});
}

void NetnsPair::register_child(pid_t pid) {
  for (auto& c : g_children) {
    pid_t expected = 0;
    if (c.compare_exchange_strong(expected, pid)) return;
  }
}

void NetnsPair::unregister_child(pid_t pid) {
  for (auto& c : g_children) {
    pid_t expected = pid;
    if (c.compare_exchange_strong(expected, 0)) return;
  }
}

}  // namespace satyrr::fault
