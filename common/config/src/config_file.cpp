// Reading a config file from disk, refusing what is not a small regular file.
#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>

#include "config_input_checks.hpp"
#include "satyrr/common/config_reader.hpp"

namespace satyrr::config::detail {
namespace {

const char* file_kind(mode_t mode) {
  if (S_ISDIR(mode)) return "a directory";
  if (S_ISCHR(mode)) return "a character device";
  if (S_ISBLK(mode)) return "a block device";
  if (S_ISFIFO(mode)) return "a FIFO";
  if (S_ISSOCK(mode)) return "a socket";
  return "not a regular file";
}

// Closes the descriptor on every path out of read_config_file.
struct FdCloser {
  int fd;
  ~FdCloser() {
    if (fd >= 0) ::close(fd);
  }
};

}  // namespace

// The whole file, refused unless it is a regular file of at most kMaxConfigFileBytes: a
// device (/dev/zero), a FIFO or a directory is refused before anything is read, and a file
// that grows while it is read is cut off at the limit and refused.
std::string read_config_file(const std::string& path) {
  struct stat st {};
  if (::stat(path.c_str(), &st) != 0) {
    throw ConfigError(path, 0, "", std::string("cannot open: ") + std::strerror(errno));
  }
  if (!S_ISREG(st.st_mode)) {
    throw ConfigError(path, 0, "",
                      std::string("is ") + file_kind(st.st_mode) + ", not a regular file; refused");
  }
  // O_NONBLOCK: should the path have been replaced by a FIFO since the stat, open must not
  // wait for a writer (fstat below refuses it).
  FdCloser f{::open(path.c_str(), O_RDONLY | O_NONBLOCK | O_CLOEXEC)};
  if (f.fd < 0) throw ConfigError(path, 0, "", std::string("cannot open: ") + std::strerror(errno));
  if (::fstat(f.fd, &st) != 0 || !S_ISREG(st.st_mode)) {
    throw ConfigError(path, 0, "",
                      std::string("is ") + file_kind(st.st_mode) + ", not a regular file; refused");
  }
  const auto too_big = [&](std::uint64_t bytes) {
    return ConfigError(path, 0, "",
                       "file is " + std::to_string(bytes) + " bytes, over the limit of " +
                           std::to_string(kMaxConfigFileBytes) +
                           " bytes (1 MiB) for a config file");
  };
  if (static_cast<std::uint64_t>(st.st_size) > kMaxConfigFileBytes)
    throw too_big(static_cast<std::uint64_t>(st.st_size));
  std::string text(static_cast<std::size_t>(st.st_size), '\0');
  std::size_t have = 0;
  char extra = 0;
  for (;;) {
    char* dst = have < text.size() ? text.data() + have : &extra;
    const std::size_t want = have < text.size() ? text.size() - have : 1;
    const ssize_t n = ::read(f.fd, dst, want);
    if (n < 0 && errno == EINTR) continue;
    if (n < 0) throw ConfigError(path, 0, "", std::string("cannot read: ") + std::strerror(errno));
    if (n == 0) break;
    if (have >= text.size()) throw too_big(have + 1);  // grew while being read
    have += static_cast<std::size_t>(n);
  }
  text.resize(have);
  return text;
}

}  // namespace satyrr::config::detail
