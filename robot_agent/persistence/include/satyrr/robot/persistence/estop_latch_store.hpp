#pragma once
// Persistence of the e-stop latch across a restart of the robot agent (file I/O: kept out of
// the pure safety core, satyrr::robot_safety, which only decides what a finding means:
// safety::supervisor_start()).
//
// Used only at setup (load) and from the agent's status thread (save on change), never in
// the loop. Handoff: the loop's SafetyOutput carries latch + latch_version; the status
// thread gives both to EstopLatchSaver::poll, which saves when the version changed.
#include <cstdint>
#include <string>

#include "satyrr/robot/safety/estop_latch.hpp"
#include "satyrr/robot/safety/supervisor_start.hpp"

namespace satyrr::robot::persistence {

using safety::EstopLatch;
using safety::SupervisorStart;

// kOk: file read and valid; kMissing: no file yet (first start); kCorrupt: unreadable or
// invalid, the caller must treat it as latched.
using LatchLoadStatus = safety::StoredLatchStatus;

struct LatchLoadResult {
  LatchLoadStatus status = LatchLoadStatus::kMissing;
  EstopLatch latch;
  std::string detail;  // why it is corrupt, for the start-up log
};

class EstopLatchStore {
 public:
  virtual ~EstopLatchStore() = default;
  virtual LatchLoadResult load() = 0;
  // Returns false and fills *error on failure.
  virtual bool save(const EstopLatch& latch, std::string* error) = 0;
};

// Text file, e.g.
//   satyrr-estop-latch 1
//   hmi 1
//   local 0
//   check 5d2c8e1f        (FNV-1a 32 of the lines above)
// written to "<path>.tmp", fsync'ed, renamed over <path>, then the folder fsync'ed, so a
// crash leaves either the old or the new file, never a torn one.
class FileEstopLatchStore final : public EstopLatchStore {
 public:
  explicit FileEstopLatchStore(std::string path) : path_(std::move(path)) {}
  LatchLoadResult load() override;
  bool save(const EstopLatch& latch, std::string* error) override;
  const std::string& path() const { return path_; }

 private:
  std::string path_;
};

// Supervisor construction from a load result (SafetySupervisor sup(cfg, start)): the rule is the
// safety core's (safety::supervisor_start(status, latch, ...), supervisor_start.hpp).
inline SupervisorStart supervisor_start(const LatchLoadResult& loaded, bool latch_store_required,
                                        bool unclean_exit) noexcept {
  return safety::supervisor_start(loaded.status, loaded.latch, latch_store_required, unclean_exit);
}

class EstopLatchSaver {
 public:
  // `saved_version`: the latch_version already persisted (0 after a clean load).
  explicit EstopLatchSaver(EstopLatchStore& store, std::uint64_t saved_version = 0)
      : store_(store), saved_version_(saved_version) {}
  // Saves when `version` differs from the last saved one, or when the last save failed
  // (retried on every call until one succeeds). Returns false on failure (error filled).
  bool poll(const EstopLatch& latch, std::uint64_t version, std::string* error);
  // Saves `latch` now (set-up: proves the store writable before anything may arm); a
  // failure is retried by the next poll().
  bool probe(const EstopLatch& latch, std::string* error);
  // The last save (poll or probe) failed.
  bool failed() const { return failed_; }
  std::uint64_t saved_version() const { return saved_version_; }

 private:
  EstopLatchStore& store_;
  std::uint64_t saved_version_;
  bool failed_ = false;
};

}  // namespace satyrr::robot::persistence
