#include "satyrr/agent/recording_config.hpp"

#include <filesystem>

#include "satyrr/common/config_table_reader.hpp"
#include "satyrr/common/field_check.hpp"

namespace satyrr::agent {

void check_rules(const RecordingConfig& c, const fields::RuleCheck& r) {
  r.require(!c.enabled || !c.dir.empty(), "dir", "must be set when recording.enabled is true");
}

void RecordingConfig::validate() const { fields::validate_fields(*this, FieldCheck("recording")); }

RecordingConfig parse_recording_config(config::ConfigSection s, const std::string& config_dir) {
  RecordingConfig c;
  config::read_table(s, c);
  if (!c.dir.empty()) {
    const std::filesystem::path p(c.dir);
    c.dir = p.is_absolute() ? p.string()
                            : (std::filesystem::path(config_dir) / p).lexically_normal().string();
  }
  c.validate();
  return c;
}

}  // namespace satyrr::agent
