#pragma once
// Restart is not re-enable: a "running" marker file beside the e-stop latch
// ("<latch_file>.running"), written when the robot agent's loop starts and removed only on
// its clean exit (after settle then cut and the motors disabled). Found at the next start,
// it says the previous run ended otherwise (crash, watchdog abort, SIGKILL, power loss): the
// supervisor then starts ESTOPPED with a local latch (safety::supervisor_start(), kUncleanExit).
// Setup and shutdown only (file I/O), never in the loop.
#include <string>

namespace satyrr::robot::persistence {

class RunMarker {
 public:
  explicit RunMarker(std::string path) : path_(std::move(path)) {}
  // The latch file's marker path.
  static std::string path_for_latch(const std::string& latch_file) {
    return latch_file + ".running";
  }

  // The marker is there (the previous run did not end cleanly). An unreadable folder counts
  // as "there" (fail safe).
  bool present() const;
  // Writes the marker (the process id), fsync'ed with its folder. Returns false and fills
  // *error on failure.
  bool write(std::string* error);
  // Clean exit: removes the marker. Returns false and fills *error on failure.
  bool remove(std::string* error);
  const std::string& path() const { return path_; }

 private:
  std::string path_;
};

}  // namespace satyrr::robot::persistence
