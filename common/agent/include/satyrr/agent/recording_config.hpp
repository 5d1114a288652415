#pragma once
// The agents' `recording:` section (both agents; default off): the agent records every
// project topic into a bag of its own (recorder/, the same code as satyrr_record), on a
// participant of its own created on the DDS set-up thread and a writer thread at
// SCHED_OTHER; the loop does not take part. A full disk stops the recording, never the agent.
#include <string>

#include "satyrr/common/config_reader.hpp"

namespace satyrr::agent {

struct RecordingConfig {
  bool enabled = false;
  std::string dir;              // folder of the bags (absolute, resolved against the config's folder);
                                // each start makes <dir>/<agent>-<UTC time>-<session>
  double max_file_mb = 256.0;   // a new .db3 file once one is this big
  double batch_period_s = 0.1;  // one transaction this often (a crash loses at most this)
  // Throws std::invalid_argument naming the field and the value.
  void validate() const;
};

// `config_dir`: the folder of the YAML file, for a relative `dir`.
RecordingConfig parse_recording_config(config::ConfigSection s, const std::string& config_dir);

}  // namespace satyrr::agent
