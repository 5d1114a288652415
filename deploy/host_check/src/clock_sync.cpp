#include "satyrr/host_check/clock_sync.hpp"

#include <cmath>
#include <cstdlib>
#include <sstream>
#include <vector>

namespace satyrr::host_check {
namespace {
std::string trim(const std::string& s) {
  const auto b = s.find_first_not_of(" \t\r");
  if (b == std::string::npos) return "";
  const auto e = s.find_last_not_of(" \t\r");
  return s.substr(b, e - b + 1);
}

// "Key   : value" lines of chronyc.
std::optional<std::string> chrony_field(const std::string& text, const std::string& key) {
  std::istringstream in(text);
  std::string line;
  while (std::getline(in, line)) {
    const auto colon = line.find(':');
    if (colon == std::string::npos) continue;
    if (trim(line.substr(0, colon)) == key) return trim(line.substr(colon + 1));
  }
  return std::nullopt;
}

// "key value" lines of pmc (whitespace separated).
std::optional<std::string> pmc_field(const std::string& text, const std::string& key) {
  std::istringstream in(text);
  std::string line;
  while (std::getline(in, line)) {
    std::istringstream words(line);
    std::string k;
    std::string v;
    if (words >> k >> v && k == key) return v;
  }
  return std::nullopt;
}

bool parse_double(const std::string& s, double& out) {
  char* end = nullptr;
  out = std::strtod(s.c_str(), &end);
  return end != s.c_str() && std::isfinite(out);
}
}  // namespace

std::optional<ClockSync> parse_chrony_tracking(const std::string& text) {
  const auto system_time = chrony_field(text, "System time");
  const auto leap = chrony_field(text, "Leap status");
  if (!system_time || !leap) return std::nullopt;
  ClockSync c;
  c.source = "chrony";
  // "0.000012345 seconds slow of NTP time"
  double seconds = 0.0;
  if (!parse_double(*system_time, seconds)) return std::nullopt;
  const bool slow = system_time->find("slow") != std::string::npos;
  c.offset_us = (slow ? -seconds : seconds) * 1e6;
  const auto ref = chrony_field(text, "Reference ID").value_or("?");
  c.synchronised = *leap != "Not synchronised" && ref.rfind("00000000", 0) != 0;
  c.detail = "reference " + ref + ", stratum " + chrony_field(text, "Stratum").value_or("?") +
             ", RMS offset " + chrony_field(text, "RMS offset").value_or("?") + ", leap status " +
             *leap;
  return c;
}

std::optional<ClockSync> parse_pmc_time_status(const std::string& text) {
  const auto offset = pmc_field(text, "master_offset");
  const auto gm_present = pmc_field(text, "gmPresent");
  if (!offset || !gm_present) return std::nullopt;
  ClockSync c;
  c.source = "ptp";
  double ns = 0.0;
  if (!parse_double(*offset, ns)) return std::nullopt;
  c.offset_us = ns / 1000.0;
  const std::string gm = pmc_field(text, "gmIdentity").value_or("?");
  // The response line: "<clock identity>-<port> seq N RESPONSE MANAGEMENT TIME_STATUS_NP".
  std::string self;
  std::istringstream in(text);
  std::string line;
  while (std::getline(in, line)) {
    if (line.find("RESPONSE MANAGEMENT TIME_STATUS_NP") == std::string::npos) continue;
    const std::string port = trim(line).substr(0, trim(line).find(' '));
    self = port.substr(0, port.rfind('-'));
  }
  const bool is_grandmaster = !self.empty() && self == gm;
  c.synchronised = *gm_present == "true" || is_grandmaster;
  c.detail = is_grandmaster ? "this host is the PTP grandmaster " + gm : "grandmaster " + gm;
  c.detail +=
      ", gmPresent " + *gm_present + " (hardware clock; phc2sys must steer the system clock)";
  return c;
}

}  // namespace satyrr::host_check
