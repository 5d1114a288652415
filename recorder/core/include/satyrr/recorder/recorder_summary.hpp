#pragma once
// The recorder's summary (YAML), as satyrr_record prints it and an agent's recording writes
// it beside its bag: state, the stop message, files, per topic received / written /
// dropped_ring / dropped_write. Call after Recorder::stop().
#include <string>

#include "satyrr/recorder/recorder.hpp"

namespace satyrr::recorder {

std::string format_recorder_summary(const Recorder& rec, const std::string& root_key);

}  // namespace satyrr::recorder
