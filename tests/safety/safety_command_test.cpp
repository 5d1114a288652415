// Non-finite and absurd command values.
#include <cmath>
#include <limits>

#include "safety_fixture.hpp"
#include "satyrr/robot/safety/command_check.hpp"

namespace satyrr::robot::safety::test {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

struct BadValue {
  const char* name;
  double TeleopSetpoint::*field;
  double value;
  SafetyReason expected;
};

const BadValue kBadValues[] = {
    {"velocity NaN", &TeleopSetpoint::forward_velocity_mps,
     std::numeric_limits<double>::quiet_NaN(), SafetyReason::kCommandNonFinite},
    {"velocity +Inf", &TeleopSetpoint::forward_velocity_mps, kInf, SafetyReason::kCommandNonFinite},
    {"velocity -Inf", &TeleopSetpoint::forward_velocity_mps, -kInf,
     SafetyReason::kCommandNonFinite},
    {"yaw NaN", &TeleopSetpoint::yaw_rate_radps, std::numeric_limits<double>::quiet_NaN(),
     SafetyReason::kCommandNonFinite},
    {"tilt accel -Inf", &TeleopSetpoint::tilt_des_accel_radps2, -kInf,
     SafetyReason::kCommandNonFinite},
    {"velocity 1e9", &TeleopSetpoint::forward_velocity_mps, 1e9, SafetyReason::kCommandOutOfRange},
    {"velocity -2.01", &TeleopSetpoint::forward_velocity_mps, -2.01,
     SafetyReason::kCommandOutOfRange},
    {"yaw 4.01", &TeleopSetpoint::yaw_rate_radps, 4.01, SafetyReason::kCommandOutOfRange},
    {"tilt 0.36", &TeleopSetpoint::tilt_des_rad, 0.36, SafetyReason::kCommandOutOfRange},
    {"tilt rate -5.1", &TeleopSetpoint::tilt_des_rate_radps, -5.1,
     SafetyReason::kCommandOutOfRange},
    {"tilt accel 101", &TeleopSetpoint::tilt_des_accel_radps2, 101.0,
     SafetyReason::kCommandOutOfRange},
};

TEST_F(SupervisorTest,
       when_command_value_non_finite_or_absurd_while_driving_expect_safe_stop_with_reason) {
  for (const auto& b : kBadValues) {
    SetUp();
    to_teleoperated();
    in.command.setpoint.*b.field = b.value;
    tick();
    EXPECT_EQ(out.state, SafetyState::kSafeStop) << b.name;
    EXPECT_EQ(out.reason, b.expected) << b.name;
    EXPECT_FALSE(out.commands_drive) << b.name << ": the bad value must never reach the reference";
    EXPECT_EQ(out.motor_mode, MotorMode::kBalancing) << b.name;
    EXPECT_EQ(out.command_status, b.expected) << b.name;
    EXPECT_EQ(out.counters.invalid_commands, 1u) << b.name;
  }
}

TEST_F(SupervisorTest, when_command_values_at_their_limits_expect_still_driving) {
  to_teleoperated();
  in.command.setpoint.forward_velocity_mps = -2.0;
  in.command.setpoint.yaw_rate_radps = 4.0;
  in.command.setpoint.tilt_des_rad = 0.35;
  in.command.setpoint.tilt_des_rate_radps = -5.0;
  in.command.setpoint.tilt_des_accel_radps2 = 100.0;
  run_for(0.1);
  EXPECT_EQ(out.state, SafetyState::kTeleoperated);
  EXPECT_TRUE(out.commands_drive);
}

TEST_F(SupervisorTest, when_non_finite_command_in_balancing_expect_no_arm_and_stays_balancing) {
  tick();
  start_stream(kSessionA);
  in.command.setpoint.forward_velocity_mps = std::numeric_limits<double>::quiet_NaN();
  arm_edge();
  EXPECT_EQ(out.state, SafetyState::kBalancing);
  EXPECT_EQ(out.command_status, SafetyReason::kCommandNonFinite);
  EXPECT_EQ(out.counters.invalid_commands, 2u) << "two distinct commands";
}

TEST_F(SupervisorTest, when_command_age_non_finite_expect_treated_as_no_command) {
  to_teleoperated();
  stop_stream();
  in.command.age_s = std::numeric_limits<double>::quiet_NaN();
  run_for(0.2);
  EXPECT_EQ(out.state, SafetyState::kSafeStop);
  EXPECT_EQ(out.reason, SafetyReason::kCommandStale);
}

TEST(CommandCheck, when_stop_mode_expect_near_zero_whatever_the_fields) {
  CommandInput c;
  c.setpoint.mode = TeleopMode::kStop;
  c.setpoint.forward_velocity_mps = 1.0;
  EXPECT_TRUE(command_near_zero(c, ArmConfig{}));
  c.setpoint.mode = TeleopMode::kVelocity;
  EXPECT_FALSE(command_near_zero(c, ArmConfig{}));
}

TEST(CommandCheck, when_nan_and_out_of_range_together_expect_non_finite_reported) {
  CommandInput c;
  c.setpoint.forward_velocity_mps = 50.0;
  c.setpoint.yaw_rate_radps = std::numeric_limits<double>::quiet_NaN();
  EXPECT_EQ(check_command_values(c, CommandLimits{}), SafetyReason::kCommandNonFinite);
}

}  // namespace
}  // namespace satyrr::robot::safety::test
