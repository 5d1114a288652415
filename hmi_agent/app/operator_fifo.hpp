#pragma once
// Operator commands from a named pipe, one word per line: "arm", "estop", "reset". Read by
// the status thread (never the loop), non-blocking. `echo arm > /run/satyrr/hmi.fifo`.
#include <string>
#include <vector>

#include "satyrr/common/unique_fd.hpp"

namespace satyrr::hmi {

class OperatorFifo {
 public:
  // Creates the FIFO when missing; throws std::runtime_error naming the path on failure.
  explicit OperatorFifo(const std::string& path);
  // Complete lines received since the last call (trimmed, empty lines dropped).
  std::vector<std::string> poll();

 private:
  std::string path_;
  UniqueFd fd_;
  std::string pending_;
};

}  // namespace satyrr::hmi
