#pragma once
// The control session's binding to the DataWriter that armed it (issue 14, authority without
// DDS Security). The supervisor records the arming command's writer with the session; from
// then on a command carrying the controlling session id from any other writer is another
// origin than the controller's: rejected (never drives, never refreshes the session) and
// counted as rejected_foreign_writer. The robot's DDS edge applies the same verdict at arrival
// (RobotDdsEdge::on_command) so such samples never reach the loop's latest slot or the link
// monitor; the supervisor's check is the core's own (it decides, the edge only applies it).
// Pure, trivially copyable.
#include <cstdint>

#include "satyrr/common/writer_id.hpp"

namespace satyrr::robot::safety {

struct ControlBinding {
  std::uint64_t session_id = 0;  // 0: nobody holds control
  WriterId writer;               // the writer of the arming command (invalid: unknown)
  bool bound() const noexcept { return session_id != 0; }
  bool operator==(const ControlBinding&) const = default;
};

enum class CommandOrigin : std::uint8_t {
  kFree,            // nobody holds control: any session may arm
  kController,      // the controlling session from its bound writer
  kForeignSession,  // another session while one holds control
  kForeignWriter,   // the controlling session's id from another writer
};

// A binding without a valid writer (a test's plain input) binds the session only.
inline CommandOrigin command_origin(const ControlBinding& b, std::uint64_t session_id,
                                       const WriterId& writer) noexcept {
  if (!b.bound()) return CommandOrigin::kFree;
  if (session_id != b.session_id) return CommandOrigin::kForeignSession;
  if (b.writer.valid() && writer != b.writer) return CommandOrigin::kForeignWriter;
  return CommandOrigin::kController;
}

}  // namespace satyrr::robot::safety
