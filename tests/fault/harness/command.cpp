#include "command.hpp"

#include <fcntl.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <csignal>
#include <cstring>
#include <stdexcept>

extern char** environ;

namespace satyrr::fault {

CommandResult run_command(const std::vector<std::string>& argv, const std::string& stdin_text) {
  int out[2];
  int in[2];
  if (pipe2(out, O_CLOEXEC) != 0 || pipe2(in, O_CLOEXEC) != 0)
    throw std::runtime_error("pipe failed");
  posix_spawn_file_actions_t fa;
  posix_spawn_file_actions_init(&fa);
  posix_spawn_file_actions_adddup2(&fa, in[0], STDIN_FILENO);
  posix_spawn_file_actions_adddup2(&fa, out[1], STDOUT_FILENO);
  posix_spawn_file_actions_adddup2(&fa, out[1], STDERR_FILENO);
  std::vector<char*> args;
  for (const auto& a : argv) args.push_back(const_cast<char*>(a.c_str()));
  args.push_back(nullptr);
  pid_t pid = -1;
  const int rc = posix_spawnp(&pid, args[0], &fa, nullptr, args.data(), environ);
  posix_spawn_file_actions_destroy(&fa);
  close(in[0]);
  close(out[1]);
  CommandResult r;
  if (rc != 0) {
    close(in[1]);
    close(out[0]);
    r.output = "cannot start " + argv[0] + ": " + std::strerror(rc);
    return r;
  }
  // Small inputs (rulesets): the pipe buffer holds them, so write before reading.
  std::signal(SIGPIPE, SIG_IGN);
  if (!stdin_text.empty() && write(in[1], stdin_text.data(), stdin_text.size()) < 0) {
    r.output = "could not write the input of " + argv[0] + "\n";
  }
  close(in[1]);
  char buf[4096];
  for (;;) {
    const ssize_t n = read(out[0], buf, sizeof buf);
    if (n > 0) {
      r.output.append(buf, static_cast<std::size_t>(n));
      continue;
    }
    if (n < 0 && errno == EINTR) continue;
    break;
  }
  close(out[0]);
  int st = 0;
  while (waitpid(pid, &st, 0) < 0 && errno == EINTR) {
  }
  r.status = WIFEXITED(st) ? WEXITSTATUS(st) : 128 + WTERMSIG(st);
  return r;
}

std::string run_checked(const std::vector<std::string>& argv, const std::string& stdin_text) {
  const CommandResult r = run_command(argv, stdin_text);
  if (r.status != 0) {
    std::string cmd;
    for (const auto& a : argv) cmd += (cmd.empty() ? "" : " ") + a;
    throw std::runtime_error("`" + cmd + "` failed (status " + std::to_string(r.status) +
                             "): " + r.output);
  }
  return r.output;
}

// nsenter switches only the network namespace: unlike `ip netns exec` it needs no mount
// changes, so it also works where / is not a mount point (a chroot, some containers).
std::vector<std::string> in_netns(const std::string& ns, std::vector<std::string> argv) {
  std::vector<std::string> full = {"nsenter", "--net=/run/netns/" + ns, "--"};
  full.insert(full.end(), argv.begin(), argv.end());
  return full;
}

}  // namespace satyrr::fault

namespace satyrr::fault {
std::string nsenter_program() {
  for (const char* p : {"/usr/bin/nsenter", "/bin/nsenter", "/usr/sbin/nsenter"}) {
    if (access(p, X_OK) == 0) return p;
  }
  throw std::runtime_error("util-linux's `nsenter` not found");
}

std::string ip_program() {
  for (const char* p : {"/usr/sbin/ip", "/sbin/ip", "/usr/bin/ip", "/bin/ip"}) {
    if (access(p, X_OK) == 0) return p;
  }
  throw std::runtime_error("iproute2's `ip` not found");
}
}  // namespace satyrr::fault
