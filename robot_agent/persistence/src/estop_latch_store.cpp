#include "satyrr/robot/persistence/estop_latch_store.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>

namespace satyrr::robot::persistence {
namespace {

constexpr const char* kMagic = "satyrr-estop-latch 1";

std::uint32_t fnv1a(const std::string& s) {
  std::uint32_t h = 2166136261u;
  for (unsigned char ch : s) {
    h ^= ch;
    h *= 16777619u;
  }
  return h;
}

std::string body_of(const EstopLatch& l) {
  std::string b = kMagic;
  b += "\nhmi ";
  b += l.hmi ? "1" : "0";
  b += "\nlocal ";
  b += l.local ? "1" : "0";
  b += "\n";
  return b;
}

std::string check_line(const std::string& body) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "check %08x\n", fnv1a(body));
  return buf;
}

LatchLoadResult corrupt(std::string why) {
  LatchLoadResult r;
  r.status = LatchLoadStatus::kCorrupt;
  r.latch = EstopLatch{true, true};
  r.detail = std::move(why);
  return r;
}

bool write_all(int fd, const std::string& s) {
  std::size_t off = 0;
  while (off < s.size()) {
    const ssize_t n = ::write(fd, s.data() + off, s.size() - off);
    if (n < 0) {
      if (errno == EINTR) continue;
      return false;
    }
    off += static_cast<std::size_t>(n);
  }
  return true;
}

}  // namespace

LatchLoadResult FileEstopLatchStore::load() {
  std::error_code ec;
  if (!std::filesystem::exists(path_, ec) && !ec) return LatchLoadResult{};
  std::ifstream f(path_, std::ios::binary);
  if (!f) return corrupt(path_ + ": cannot open: " + std::strerror(errno));
  std::ostringstream ss;
  ss << f.rdbuf();
  const std::string text = ss.str();
  for (int hmi = 0; hmi < 2; ++hmi) {
    for (int local = 0; local < 2; ++local) {
      const EstopLatch l{hmi == 1, local == 1};
      const std::string body = body_of(l);
      if (text == body + check_line(body)) {
        LatchLoadResult r;
        r.status = LatchLoadStatus::kOk;
        r.latch = l;
        return r;
      }
    }
  }
  return corrupt(path_ + ": not a valid e-stop latch file (" + std::to_string(text.size()) +
                 " bytes)");
}

bool FileEstopLatchStore::save(const EstopLatch& latch, std::string* error) {
  const std::string body = body_of(latch);
  const std::string text = body + check_line(body);
  const std::string tmp = path_ + ".tmp";
  auto fail = [&](const char* what) {
    if (error) *error = tmp + ": " + what + ": " + std::strerror(errno);
    return false;
  };
  const int fd = ::open(tmp.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
  if (fd < 0) return fail("open");
  if (!write_all(fd, text) || ::fsync(fd) != 0) {
    const int saved = errno;
    ::close(fd);
    errno = saved;
    return fail("write");
  }
  if (::close(fd) != 0) return fail("close");
  if (std::rename(tmp.c_str(), path_.c_str()) != 0) return fail("rename");
  auto dir = std::filesystem::path(path_).parent_path();
  if (dir.empty()) dir = ".";
  const int dfd = ::open(dir.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
  if (dfd >= 0) {
    ::fsync(dfd);
    ::close(dfd);
  }
  return true;
}

bool EstopLatchSaver::poll(const EstopLatch& latch, std::uint64_t version, std::string* error) {
  if (version == saved_version_ && !failed_) return true;
  failed_ = !store_.save(latch, error);
  if (failed_) return false;
  saved_version_ = version;
  return true;
}

bool EstopLatchSaver::probe(const EstopLatch& latch, std::string* error) {
  failed_ = !store_.save(latch, error);
  return !failed_;
}

}  // namespace satyrr::robot::persistence
