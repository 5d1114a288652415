#pragma once
// The agents' `recording:` section (both agents; default off): the agent records every
// project topic into a bag of its own (recorder/, the same code as satyrr_record), on a
// participant of its own created on the DDS set-up thread and a writer thread at
// SCHED_OTHER; the loop does not take part. A full disk stops the recording, never the agent.
#include <string>

#include "satyrr/common/config_fields.hpp"
#include "satyrr/common/config_reader.hpp"
#include "satyrr/common/range.hpp"

namespace satyrr::agent {

struct RecordingConfig {
  bool enabled = false;
  std::string dir;  // folder of the bags (absolute, resolved against the config's folder);
                    // each start makes <dir>/<agent>-<UTC time>-<session>
  double max_file_mb = 256.0;   // a new .db3 file once one is this big
  double batch_period_s = 0.1;  // one transaction this often (a crash loses at most this)
  // Throws std::invalid_argument naming the field and the value.
  void validate() const;
};

// The field table (satyrr/common/config_fields.hpp): each key once.
template <class V, fields::Of<RecordingConfig> C>
void visit_fields(V& v, C& c) {
  v.boolean("enabled", c.enabled, "record every project topic into a bag of the agent's own");
  v.string("dir", c.dir,
           "folder of the bags (relative: to the config's folder); each start makes "
           "<dir>/<agent>-<UTC time>-<session>");
  v.number("max_file_mb", c.max_file_mb, Range::closed(0.01, 1e6),
           "a new .db3 file once one is this big");
  v.number("batch_period_s", c.batch_period_s, Range::closed(0.001, 10.0),
           "one transaction this often (a crash loses at most this)");
}
// A folder when enabled.
void check_rules(const RecordingConfig& c, const fields::RuleCheck& r);

// `config_dir`: the folder of the YAML file, for a relative `dir`.
RecordingConfig parse_recording_config(config::ConfigSection s, const std::string& config_dir);

}  // namespace satyrr::agent
