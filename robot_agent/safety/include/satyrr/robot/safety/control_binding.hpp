#pragma once
// The control session's binding to the DataWriter that armed it (issue 14, authority without
// DDS Security). The supervisor records the arming command's writer with the session; from
// then on a command carrying the controlling session id from any other writer is another
// origin than the controller's: rejected (never drives, never refreshes the session) and
// counted as rejected_foreign_writer. The robot's DDS edge applies the same verdict at arrival
// (RobotDdsEdge::on_command) so such samples never reach the loop's latest slot or the link
// monitor; the supervisor's check is the core's own (it decides, the edge only applies it).
// The verdict on a command is command_origin() (authority_rule.hpp). Pure, trivially copyable.
#include <cstdint>

#include "satyrr/common/writer_id.hpp"

namespace satyrr::robot::safety {

struct ControlBinding {
  std::uint64_t session_id = 0;  // 0: nobody holds control
  WriterId writer;               // the writer of the arming command (invalid: unknown)
  bool bound() const noexcept { return session_id != 0; }
  bool operator==(const ControlBinding&) const = default;
};

}  // namespace satyrr::robot::safety
