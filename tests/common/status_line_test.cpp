// The agents' status line fits 80 columns in typical and worst cases and keeps the safety
// state, the reason when there is room, both link directions and every warning.
#include "satyrr/agent/status_line.hpp"

#include <gtest/gtest.h>

namespace satyrr::agent {
namespace {

LinkBrief link_of(double loss, double p99) { return {true, loss, true, p99, false}; }

StatusLineParts typical_robot() {
  StatusLineParts p;
  p.who = "robot";
  p.state = "TELEOPERATED";
  p.reason = "armed";
  p.detail = "v 0.75/0.80";
  p.hmi_to_robot = link_of(0.0, 0.45);
  p.robot_to_hmi = link_of(0.1, 0.30);
  return p;
}

TEST(StatusLine, when_typical_robot_expect_everything_on_one_line_within_80_columns) {
  const std::string s = compose_status_line(typical_robot());
  EXPECT_EQ(s, "robot TELEOPERATED (armed) v 0.75/0.80 h>r 0.0% 0.45ms r>h 0.1% 0.30ms");
  EXPECT_LE(s.size(), kStatusLineColumns);
}

TEST(StatusLine, when_peer_view_unknown_expect_dash_for_that_direction) {
  StatusLineParts p = typical_robot();
  p.robot_to_hmi = LinkBrief{};
  p.hmi_to_robot.one_way_valid = false;
  const std::string s = compose_status_line(p);
  EXPECT_NE(s.find("h>r 0.0% -ms"), std::string::npos) << s;
  EXPECT_NE(s.find("r>h -"), std::string::npos) << s;
}

TEST(StatusLine, when_peer_stats_stale_expect_old_mark) {
  StatusLineParts p = typical_robot();
  p.robot_to_hmi.stale = true;
  EXPECT_NE(compose_status_line(p).find("r>h 0.1% 0.30ms?"), std::string::npos);
}

TEST(StatusLine, when_worst_case_expect_state_warnings_and_both_directions_kept_within_80_columns) {
  StatusLineParts p;
  p.who = "robot";
  p.state = "SAFE_STOP";
  p.reason = "command_out_of_range";
  p.detail = "v -12.34/-12.34";
  p.hmi_to_robot = link_of(100.0, 12345.67);
  p.hmi_to_robot.stale = true;
  p.robot_to_hmi = link_of(100.0, 9999.99);
  p.robot_to_hmi.stale = true;
  // (An e-stop is the state ESTOPPED on the robot; the HMI's line has the E-STOP word.)
  p.warnings = {"FLT 12", security_warning(true, 0), wire_warning({"hmi v2"}, 123)};
  const std::string s = compose_status_line(p);
  EXPECT_LE(s.size(), kStatusLineColumns) << s;
  EXPECT_EQ(s.rfind("robot SAFE_STOP ", 0), 0u) << s;
  for (const char* part :
       {"h>r 100%?", "r>h 100%?", "FLT 12", "INSECURE", "INCOMPAT hmi v2", "UNDEC 123"}) {
    EXPECT_NE(s.find(part), std::string::npos) << "lost " << part << ": " << s;
  }
  EXPECT_EQ(s.find("v -12.34"), std::string::npos) << "the detail goes first: " << s;
}

TEST(StatusLine, when_reason_does_not_fit_expect_it_shortened_with_tilde_and_state_kept) {
  StatusLineParts p = typical_robot();
  p.state = "ESTOPPED";
  p.reason = "latch_store_corrupt_and_a_much_longer_reason_name";
  p.warnings = {"E-STOP", "INSECURE", "AUTH-REF 3"};
  const std::string s = compose_status_line(p);
  EXPECT_EQ(s.size(), kStatusLineColumns) << s;
  EXPECT_NE(s.find("robot ESTOPPED (latch_store"), std::string::npos) << s;
  EXPECT_NE(s.find("~)"), std::string::npos) << s;
  EXPECT_NE(s.find("AUTH-REF 3"), std::string::npos) << s;
}

TEST(StatusLine, when_hmi_link_down_expect_state_word_and_no_empty_reason_brackets) {
  StatusLineParts p;
  p.who = "hmi";
  p.state = "LINK-DOWN";
  p.detail = "cmd 0.00";
  p.warnings = {"", "E-STOP"};
  const std::string s = compose_status_line(p);
  EXPECT_EQ(s, "hmi LINK-DOWN cmd 0.00 h>r - r>h - E-STOP");
}

TEST(StatusLine, when_no_line_can_fit_expect_hard_cut_at_the_column_limit) {
  StatusLineParts p = typical_robot();
  p.warnings = {std::string(200, 'W')};
  EXPECT_EQ(compose_status_line(p).size(), kStatusLineColumns);
}

TEST(StatusLineWarnings, when_secure_and_clean_expect_no_words) {
  EXPECT_EQ(security_warning(false, 0), "");
  EXPECT_EQ(security_warning(true, 2), "INSECURE");
  EXPECT_EQ(security_warning(false, 2), "AUTH-REF 2");
  EXPECT_EQ(wire_warning({}, 0), "");
  EXPECT_EQ(wire_warning({}, 5), "UNDEC 5");
  EXPECT_EQ(wire_warning({"hmi v2"}, 5), "INCOMPAT hmi v2 UNDEC 5");
  EXPECT_EQ(wire_warning({"hmi v2", "hmi v3"}, 0), "INCOMPAT hmi v2 INCOMPAT hmi v3");
}

TEST(StatusLineBrief, when_link_snapshot_has_samples_expect_loss_and_one_way_p99) {
  link::LinkSnapshot snap;
  EXPECT_FALSE(brief_of(snap).known);
  snap.rx.received = 10;
  snap.rx.loss_percent_window = 2.5;
  snap.rx.one_way = {true, 10, 0.2, 0.7, 0.8, 0.9};
  const LinkBrief b = brief_of(snap);
  EXPECT_TRUE(b.known);
  EXPECT_DOUBLE_EQ(b.loss_percent_window, 2.5);
  EXPECT_TRUE(b.one_way_valid);
  EXPECT_DOUBLE_EQ(b.one_way_p99_ms, 0.7);
}

}  // namespace
}  // namespace satyrr::agent
