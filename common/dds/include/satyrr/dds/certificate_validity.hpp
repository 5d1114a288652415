#pragma once
// The validity period of the X.509 certificates an agent hands DDS Security, read with
// OpenSSL's libcrypto (which Fast DDS links anyway), so that a host whose clock is not yet
// set (no RTC, chrony not synchronised) is told so by name instead of Fast DDS's opaque
// "could not create the participant". Setup only.
#include <cstdint>
#include <string>
#include <vector>

#include "satyrr/dds/security_config.hpp"

namespace satyrr::dds {

struct CertificateValidity {
  std::string file;
  std::int64_t not_before_s = 0;  // Unix time
  std::int64_t not_after_s = 0;
};

// Throws std::runtime_error naming the file when it is not a readable PEM certificate.
CertificateValidity read_certificate_validity(const std::string& pem_file);

enum class ValidityVerdict { kValid, kNotYetValid, kExpired };
struct ValidityCheck {
  ValidityVerdict verdict = ValidityVerdict::kValid;
  std::string message;  // names the file, its period and this clock; empty when valid
};
// The first certificate of `certs` not valid at `now_s` (expired before not-yet-valid).
ValidityCheck check_validity(const std::vector<CertificateValidity>& certs, std::int64_t now_s);

// The certificates of an enabled config (identity CA, identity, permissions CA). Waits while
// one is not yet valid (clock not set), up to c.clock_wait_s, printing why once on stderr;
// throws std::runtime_error naming the certificate when one has expired or the wait ends.
void wait_for_valid_certificates(const SecurityConfig& c, const char* who);

// "2026-12-21T04:17:34Z"
std::string utc_text(std::int64_t unix_s);

}  // namespace satyrr::dds
