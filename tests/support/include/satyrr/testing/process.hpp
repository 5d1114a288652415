#pragma once
// Child processes for whole-system tests: start an agent with arguments, capture its
// stdout/stderr into files, wait with a timeout, signal it. The destructor kills a child
// that is still running, so a failing test never leaves agents behind.
#include <sys/types.h>

#include <optional>
#include <string>
#include <vector>

namespace satyrr::testing {

class ChildProcess {
 public:
  ChildProcess(const std::string& program, const std::vector<std::string>& args,
               const std::string& log_prefix);
  ~ChildProcess();
  ChildProcess(const ChildProcess&) = delete;
  ChildProcess& operator=(const ChildProcess&) = delete;

  pid_t pid() const { return pid_; }
  void signal(int sig) const;
  // Waits up to timeout_s; returns the exit status (128+signal when killed) or nullopt.
  std::optional<int> wait(double timeout_s);
  std::string stdout_text() const;
  std::string stderr_text() const;

 private:
  pid_t pid_ = -1;
  std::optional<int> status_;
  std::string out_path_;
  std::string err_path_;
};

// A fresh folder under $TMPDIR (or /tmp) for one test's files.
std::string make_temp_dir(const std::string& tag);
std::string read_file(const std::string& path);
void write_file(const std::string& path, const std::string& text);

}  // namespace satyrr::testing
