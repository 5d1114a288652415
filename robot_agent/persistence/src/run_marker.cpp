#include "satyrr/robot/persistence/run_marker.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <filesystem>

namespace satyrr::robot::persistence {
namespace {

void fsync_folder_of(const std::string& path) {
  auto dir = std::filesystem::path(path).parent_path();
  if (dir.empty()) dir = ".";
  const int dfd = ::open(dir.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
  if (dfd >= 0) {
    ::fsync(dfd);
    ::close(dfd);
  }
}

}  // namespace

bool RunMarker::present() const {
  std::error_code ec;
  const bool exists = std::filesystem::exists(std::filesystem::symlink_status(path_, ec));
  return exists || (ec && ec != std::errc::no_such_file_or_directory);
}

bool RunMarker::write(std::string* error) {
  const std::string text = "robot_agent " + std::to_string(::getpid()) + "\n";
  const int fd = ::open(path_.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0600);
  if (fd < 0) {
    if (error) *error = path_ + ": open: " + std::strerror(errno);
    return false;
  }
  const bool ok = ::write(fd, text.data(), text.size()) == static_cast<ssize_t>(text.size()) &&
                  ::fsync(fd) == 0;
  const int saved = errno;
  ::close(fd);
  if (!ok) {
    if (error) *error = path_ + ": write: " + std::strerror(saved);
    return false;
  }
  fsync_folder_of(path_);
  return true;
}

bool RunMarker::remove(std::string* error) {
  if (::unlink(path_.c_str()) != 0 && errno != ENOENT) {
    if (error) *error = path_ + ": unlink: " + std::strerror(errno);
    return false;
  }
  fsync_folder_of(path_);
  return true;
}

}  // namespace satyrr::robot::persistence
