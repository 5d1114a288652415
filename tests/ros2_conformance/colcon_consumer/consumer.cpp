// Uses the colcon-built satyrr_v2_msgs (colcon_build_test.sh renames it to the wire major's
// package) as a ROS 2 node's code would: the C++ message and a constant, the C message's
// create/destroy (rosidl_generator_c library), and the C++ introspection typesupport. Prints
// RobotState's members in order, one a line, for colcon_build_test.sh to compare with the .msg.
#include <satyrr_v2_msgs/msg/robot_state.h>

#include <cstdio>
#include <rosidl_typesupport_introspection_cpp/message_introspection.hpp>
#include <rosidl_typesupport_introspection_cpp/message_type_support_decl.hpp>
#include <satyrr_v2_msgs/msg/robot_state.hpp>
#include <satyrr_v2_msgs/msg/teleop_command.hpp>

int main() {
  satyrr_v2_msgs::msg::RobotState s;
  s.safety_state = satyrr_v2_msgs::msg::RobotState::SAFETY_STATE_ESTOPPED;
  s.header.seq = 1;
  s.wheel_torque_nm[1] = 0.5;
  satyrr_v2_msgs::msg::TeleopCommand c;
  c.mode = satyrr_v2_msgs::msg::TeleopCommand::COMMAND_MODE_VELOCITY;
  if (s.safety_state != 7 || c.mode != 1) return 1;

  satyrr_v2_msgs__msg__RobotState* cs = satyrr_v2_msgs__msg__RobotState__create();
  if (cs == nullptr) return 1;
  cs->safety_state = satyrr_v2_msgs__msg__RobotState__SAFETY_STATE_FALLEN;
  const bool c_ok = cs->safety_state == 5;
  satyrr_v2_msgs__msg__RobotState__destroy(cs);
  if (!c_ok) return 1;

  const rosidl_message_type_support_t* ts =
      rosidl_typesupport_introspection_cpp::get_message_type_support_handle<
          satyrr_v2_msgs::msg::RobotState>();
  const auto* members =
      static_cast<const rosidl_typesupport_introspection_cpp::MessageMembers*>(ts->data);
  for (uint32_t i = 0; i < members->member_count_; ++i) {
    std::printf("%s\n", members->members_[i].name_);
  }
  return 0;
}
