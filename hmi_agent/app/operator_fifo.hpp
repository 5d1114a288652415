#pragma once
// Operator commands from a named pipe, one word per line: "arm", "estop", "reset". Read by
// the status thread (never the loop), non-blocking. `echo arm > /run/satyrr/hmi.fifo`.
#include <string>
#include <vector>

namespace satyrr::hmi {

class OperatorFifo {
 public:
  // Creates the FIFO when missing; throws std::runtime_error naming the path on failure.
  explicit OperatorFifo(const std::string& path);
  ~OperatorFifo();
  OperatorFifo(const OperatorFifo&) = delete;
  OperatorFifo& operator=(const OperatorFifo&) = delete;
  // Complete lines received since the last call (trimmed, empty lines dropped).
  std::vector<std::string> poll();

 private:
  std::string path_;
  int fd_ = -1;
  std::string pending_;
};

}  // namespace satyrr::hmi
