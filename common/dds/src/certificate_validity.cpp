#include "satyrr/dds/certificate_validity.hpp"

#include <openssl/pem.h>
#include <openssl/x509.h>

#include <chrono>
#include <cstdio>
#include <ctime>
#include <memory>
#include <stdexcept>
#include <thread>

namespace satyrr::dds {
namespace {

std::int64_t to_unix(const ASN1_TIME* t, const std::string& file) {
  std::tm tm{};
  if (t == nullptr || ASN1_TIME_to_tm(t, &tm) != 1) {
    throw std::runtime_error("DDS Security: unreadable validity dates in certificate " + file);
  }
  return static_cast<std::int64_t>(timegm(&tm));
}

std::int64_t unix_now_s() {
  return std::chrono::duration_cast<std::chrono::seconds>(
             std::chrono::system_clock::now().time_since_epoch())
      .count();
}

}  // namespace

std::string utc_text(std::int64_t unix_s) {
  const std::time_t t = static_cast<std::time_t>(unix_s);
  std::tm tm{};
  gmtime_r(&t, &tm);
  char buf[32];
  std::strftime(buf, sizeof buf, "%Y-%m-%dT%H:%M:%SZ", &tm);
  return buf;
}

CertificateValidity read_certificate_validity(const std::string& pem_file) {
  std::unique_ptr<std::FILE, int (*)(std::FILE*)> f(std::fopen(pem_file.c_str(), "r"),
                                                    &std::fclose);
  if (!f) throw std::runtime_error("DDS Security: cannot open certificate " + pem_file);
  std::unique_ptr<X509, void (*)(X509*)> cert(PEM_read_X509(f.get(), nullptr, nullptr, nullptr),
                                              &X509_free);
  if (!cert)
    throw std::runtime_error("DDS Security: " + pem_file + " is not a PEM X.509 certificate");
  CertificateValidity v;
  v.file = pem_file;
  v.not_before_s = to_unix(X509_get0_notBefore(cert.get()), pem_file);
  v.not_after_s = to_unix(X509_get0_notAfter(cert.get()), pem_file);
  return v;
}

ValidityCheck check_validity(const std::vector<CertificateValidity>& certs, std::int64_t now_s) {
  for (const auto& c : certs) {
    if (now_s > c.not_after_s) {
      return {ValidityVerdict::kExpired,
              "certificate " + c.file + " expired at " + utc_text(c.not_after_s) +
                  " (this clock: " + utc_text(now_s) + "); issue a new one (satyrr-pki rotate)"};
    }
  }
  for (const auto& c : certs) {
    if (now_s < c.not_before_s) {
      return {ValidityVerdict::kNotYetValid,
              "certificate " + c.file + " is not yet valid: valid from " +
                  utc_text(c.not_before_s) + " but this clock says " + utc_text(now_s) +
                  " (clock not set? chrony not synchronised?)"};
    }
  }
  return {};
}

void wait_for_valid_certificates(const SecurityConfig& c, const char* who) {
  if (!c.enabled) return;
  const std::vector<CertificateValidity> certs = {read_certificate_validity(c.identity_ca),
                                                  read_certificate_validity(c.identity_certificate),
                                                  read_certificate_validity(c.permissions_ca)};
  const auto start = std::chrono::steady_clock::now();
  bool told = false;
  for (;;) {
    const ValidityCheck v = check_validity(certs, unix_now_s());
    if (v.verdict == ValidityVerdict::kValid) {
      if (told)
        std::fprintf(stderr, "%s: DDS Security: the clock is set now; certificates valid\n", who);
      return;
    }
    if (v.verdict == ValidityVerdict::kExpired)
      throw std::runtime_error("DDS Security: " + v.message);
    const double waited_s =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    if (waited_s >= c.clock_wait_s) {
      throw std::runtime_error("DDS Security: " + v.message + "; gave up after waiting " +
                               std::to_string(static_cast<int>(c.clock_wait_s)) +
                               " s (security.clock_wait_s)");
    }
    if (!told) {
      std::fprintf(stderr, "%s: DDS Security: %s; waiting up to %.0f s for the clock\n", who,
                   v.message.c_str(), c.clock_wait_s);
      told = true;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(500));
  }
}

}  // namespace satyrr::dds
