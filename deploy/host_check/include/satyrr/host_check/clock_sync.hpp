#pragma once
// Clock synchronisation status parsed from `chronyc -n tracking` or linuxptp's
// `pmc -u -b 0 'GET TIME_STATUS_NP'` output.
#include <optional>
#include <string>

namespace satyrr::host_check {

struct ClockSync {
  std::string source;  // "chrony" or "ptp"
  bool synchronised = false;
  double offset_us = 0.0;  // signed: system (or PTP hardware) clock minus its reference
  std::string detail;      // reference, stratum / grandmaster, RMS offset
};

// nullopt when `text` is not a tracking report (e.g. "506 Cannot talk to daemon").
// Offset: "System time : X seconds fast|slow of NTP time" (fast: positive).
std::optional<ClockSync> parse_chrony_tracking(const std::string& text);
// Offset: master_offset (ns). Synchronised when gmPresent is true, or when this host is
// itself the grandmaster (gmIdentity equals the responding port's clock identity).
std::optional<ClockSync> parse_pmc_time_status(const std::string& text);

}  // namespace satyrr::host_check
