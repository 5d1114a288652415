// The monitor's snapshot JSON: every section and field the page reads, ids as hex strings,
// names escaped, non-finite numbers as null.
#include "satyrr/monitor/snapshot_json.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

namespace satyrr::monitor {
namespace {

MonitorSnapshot typical() {
  MonitorSnapshot s;
  s.t_s = 12.5;
  s.robot.stream = {true, 250, 0.004};
  s.robot.session_id = 0x0123456789abcdefULL;
  s.robot.safety_state = "TELEOPERATED";
  s.robot.safety_reason = "armed";
  s.robot.velocity_mps = 0.75;
  s.robot.velocity_des_mps = 0.8;
  s.robot.wheel_torque_nm[0] = -1.25;
  s.robot.wheel_torque_nm[1] = 2.5;
  s.robot.device_fault_flags = 0x3;
  s.robot.device_faults = {"IMU stale", "CAN bus-off"};
  s.command.stream = {true, 1000, 0.001};
  s.command.mode = "velocity";
  s.command.source = "torso";
  s.command.forward_velocity_mps = 0.8;
  s.hmi.p_x_input_m = 0.021;
  s.hmi.stop_reason = "none";
  s.link_command.stream = {true, 10, 0.1};
  s.link_command.loss_percent_window = 1.5;
  s.link_command.one_way = {true, 0.21, 0.45, 1.2};
  s.link_command.one_way_method = "sync";
  s.link_state.one_way = {false, 0.0, 0.0, 0.0};
  s.secure = true;
  return s;
}

TEST(SnapshotJson, when_typical_snapshot_expect_every_section_and_value_the_page_reads) {
  const std::string j = to_json(typical());
  EXPECT_EQ(j.front(), '{');
  EXPECT_EQ(j.back(), '}');
  EXPECT_EQ(j.find('\n'), std::string::npos) << "one SSE data line";
  for (const char* part :
       {"\"t_s\":12.5",
        "\"robot\":{\"stream\":{\"received\":true,\"samples\":250,\"age_s\":0.004}",
        "\"safety_state\":\"TELEOPERATED\"",
        "\"safety_reason\":\"armed\"",
        "\"velocity_mps\":0.75",
        "\"velocity_des_mps\":0.8",
        "\"wheel_torque_nm\":[-1.25,2.5]",
        "\"device_faults\":[\"IMU stale\",\"CAN bus-off\"]",
        "\"device_fault_flags\":3",
        "\"command\":{",
        "\"mode\":\"velocity\"",
        "\"source\":\"torso\"",
        "\"hmi\":{",
        "\"p_x_input_m\":0.021",
        "\"link_command\":{",
        "\"loss_percent_window\":1.5",
        "\"one_way\":{\"valid\":true,\"p50_ms\":0.21,\"p99_ms\":0.45,\"max_ms\":1.2}",
        "\"one_way_method\":\"sync\"",
        "\"link_state\":{",
        "\"secure\":true"}) {
    EXPECT_NE(j.find(part), std::string::npos) << "missing " << part << " in " << j;
  }
}

TEST(SnapshotJson, when_session_id_exceeds_53_bits_expect_exact_hex_string) {
  const std::string j = to_json(typical());
  EXPECT_NE(j.find("\"session_id\":\"0123456789abcdef\""), std::string::npos) << j;
}

TEST(SnapshotJson, when_values_are_not_finite_expect_null) {
  MonitorSnapshot s = typical();
  s.robot.pitch_rad = std::numeric_limits<double>::quiet_NaN();
  s.robot.velocity_mps = std::numeric_limits<double>::infinity();
  s.hmi.actuator_force_n[1] = -std::numeric_limits<double>::infinity();
  const std::string j = to_json(s);
  EXPECT_NE(j.find("\"pitch_rad\":null"), std::string::npos) << j;
  EXPECT_NE(j.find("\"velocity_mps\":null"), std::string::npos) << j;
  EXPECT_NE(j.find("\"actuator_force_n\":[0,null]"), std::string::npos) << j;
  EXPECT_EQ(j.find("nan"), std::string::npos);
  EXPECT_EQ(j.find("inf"), std::string::npos);
}

TEST(SnapshotJson, when_never_received_expect_received_false_and_empty_fault_list) {
  const std::string j = to_json(MonitorSnapshot{});
  EXPECT_NE(j.find("\"robot\":{\"stream\":{\"received\":false,\"samples\":0,\"age_s\":0}"),
            std::string::npos)
      << j;
  EXPECT_NE(j.find("\"device_faults\":[]"), std::string::npos) << j;
}

TEST(JsonString, when_text_has_quotes_backslashes_and_control_characters_expect_them_escaped) {
  EXPECT_EQ(json_string("a\"b\\c\nd\te\x01"), "\"a\\\"b\\\\c\\nd\\te\\u0001\"");
  EXPECT_EQ(json_string(""), "\"\"");
  EXPECT_EQ(json_string("wheel_left no reply"), "\"wheel_left no reply\"");
}

}  // namespace
}  // namespace satyrr::monitor
