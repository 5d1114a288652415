#include "satyrr/agent/recording_config.hpp"

#include <filesystem>

#include "satyrr/common/field_check.hpp"

namespace satyrr::agent {

void RecordingConfig::validate() const {
  const FieldCheck check("recording");
  check.require(!enabled || !dir.empty(), "dir", "must be set when recording.enabled is true");
  check.range("max_file_mb", max_file_mb, Range::closed(0.01, 1e6));
  check.range("batch_period_s", batch_period_s, Range::closed(0.001, 10.0));
}

RecordingConfig parse_recording_config(config::ConfigSection s, const std::string& config_dir) {
  RecordingConfig c;
  c.enabled = s.boolean("enabled", c.enabled);
  const std::string dir = s.string("dir", "");
  if (!dir.empty()) {
    const std::filesystem::path p(dir);
    c.dir = p.is_absolute() ? p.string() : (std::filesystem::path(config_dir) / p).lexically_normal().string();
  }
  c.max_file_mb = s.number("max_file_mb", c.max_file_mb, config::Range::closed(0.01, 1e6));
  c.batch_period_s = s.number("batch_period_s", c.batch_period_s, config::Range::closed(0.001, 10.0));
  if (c.enabled && c.dir.empty()) s.fail("dir", "must be set when recording.enabled is true");
  s.finish();
  c.validate();
  return c;
}

}  // namespace satyrr::agent
