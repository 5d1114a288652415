#pragma once
// One run of a course, the whole chain in one process, lock-step (no wall clock anywhere):
//
//   PilotModel (delayed view of the true pose -> wish) -> the pilot's mapping inverted:
//     HMI:      lean/twist target of the simulated pilot body (hmi_sim::SimulatedPilot, via
//               SimHmiDevice: raw load cells, actuator lengths) -> HmiLoop (HmiPipeline)
//     joystick: stick deflection through a first-order hand lag -> Linux js events into a
//               pipe -> JoystickDevice (the real parser) -> HmiLoop
//   -> TeleopCommand / OperatorControl (generated types, CDR serialised) -> TransportModel
//   -> deserialised -> RobotLoop<RobotCore> (the agent's safety supervisor + controller) over
//      RobotDevices with the frame-level simulation (Mini Cheetah CAN frames on the virtual
//      bus, VN-100 packets through the real parser; robot.yaml's sim_can / sim_packets)
//   -> RobotState (CDR) -> TransportModel -> HmiLoop's robot sample (arming, link).
// The HMI steps every 1 ms, the robot every 1/833 s, on one integer-ns time line (the robot's
// plant time is the clock of both): the same seed gives the same run, bit for bit.
// Sequence: the robot balances by itself, the HMI's simulated operator arms it (auto_arm),
// the 3 s countdown starts when the robot is teleoperated, the pilot starts start_delay_s
// after its end, the RunJudge decides.
// The conversions between wire and loop are the agents' own (robot_wire_convert,
// hmi_wire_convert); the parts are in chain/src (see experiment_run.cpp).
#include <array>
#include <cstddef>
#include <cstdint>
#include <functional>
#include <string>
#include <utility>
#include <vector>

#include "satyrr/experiment/course.hpp"
#include "satyrr/experiment/pilot_model.hpp"
#include "satyrr/experiment/results.hpp"
#include "satyrr/experiment/transport_model.hpp"

namespace satyrr::experiment {

enum class InputDevice { kHmi, kJoystick };
enum class Mapping { kVelocity, kAcceleration };
const char* to_string(InputDevice d) noexcept;
const char* to_string(Mapping m) noexcept;

struct RunSpec {
  std::string combination;  // label in the results
  Course course;
  InputDevice input = InputDevice::kHmi;
  Mapping mapping = Mapping::kVelocity;
  std::string robot_config;   // robot_agent's yaml (sim_can / sim_packets backends)
  std::string hmi_config;     // hmi_agent's yaml
  std::string pilot_profile;  // the HMI pilot profile (mapping gains)
  double gain_scale = 1.0;    // velocity mapping's slopes and xdot_max x this (experiment 2)
  PilotParams pilot;          // before the run's variation (vary_for_run(seed))
  TransportParams transport;
  double plant_integration_rate_hz = 833.0;
  std::uint64_t seed = 1;
  int run = 0;
  // Plant overrides (the paper-matching oscillation profile); < 0: robot_model.yaml's.
  double actuation_delay_s = -1.0;
  double wheel_coulomb_friction_nm = -1.0;
  // Disturbance: a horizontal push on the body (tests: a run that falls).
  double push_force_n = 0.0;
  double push_from_s = 0.0, push_until_s = 0.0;  // run time (0 = start of the countdown)
  double stand_still_s = 0.0;  // > 0: no pilot, only stand this long after arming (oscillation)
  bool keep_trace = true;
  // An extra lean (m, added to the pilot's lean target before its limits) from what the
  // pilot feels: called every HMI step with the run time and the torso actuators' commanded
  // forces (spring + rendered force feedback, N). Empty: none. The hook for a pilot balance
  // reflex that leans against a rendered torso force (composed in from outside).
  std::function<double(double run_t_s, const std::array<double, 2>& actuator_force_n)> lean_offset;
};

// The wire topics a run's trace keeps (write_trace_bag names them as the agents' topics).
enum class TraceTopic : std::uint8_t { kTeleopCommand, kOperatorControl, kRobotState, kHmiState };
inline constexpr std::size_t kTraceTopics = static_cast<std::size_t>(TraceTopic::kHmiState) + 1;

// One row of the per-run trace (robot step rate).
struct TraceRow {
  double t_s = 0.0;  // run time: 0 at the start of the countdown
  double x_m = 0.0, y_m = 0.0, yaw_rad = 0.0, pitch_rad = 0.0, speed_mps = 0.0;  // truth
  double odo_x_m = 0.0, odo_y_m = 0.0;  // wheel odometry (the robot's estimate)
  double est_x_m = 0.0, est_speed_mps = 0.0, est_pitch_rad = 0.0;
  double des_x_m = 0.0, des_speed_mps = 0.0, des_tilt_rad = 0.0, des_yaw_rate_radps = 0.0;
  double wheel_torque_l_nm = 0.0, wheel_torque_r_nm = 0.0, hip_torque_l_nm = 0.0,
         hip_torque_r_nm = 0.0;
  double pilot_cop_x_m = 0.0, pilot_lean_m = 0.0, pilot_twist_rad = 0.0, theta_h_rad = 0.0;
  double cmd_speed_mps = 0.0, cmd_yaw_rate_radps = 0.0, cmd_tilt_rad = 0.0;
  double wish_speed_mps = 0.0, wish_yaw_rate_radps = 0.0;
  int safety_state = 0;
};

struct RunOutput {
  RunResult result;
  std::vector<TraceRow> trace;  // keep_trace
  double go_s = 0.0;            // run time of the go signal
  double simulated_s = 0.0;     // harness time simulated (arming included)
  std::uint64_t commands_sent = 0, commands_lost = 0, states_sent = 0;
  std::array<int, kMaxCones> cone_sides{};
  // Standing oscillation (stand_still_s): peak-to-peak / 2 of the wheel position, last 60 %.
  double standing_amplitude_m = 0.0;
  // Bag (the wire messages of the run: TeleopCommand, OperatorControl, RobotState, HmiState)
  std::vector<std::pair<TraceTopic, std::vector<std::uint8_t>>> wire;  // (topic, CDR bytes)
  std::vector<std::int64_t> wire_stamp_ns;
};

// Setup throws (config errors, pipe creation); the run itself has no failure path.
RunOutput run_course(const RunSpec& spec);

// The trace as CSV (header line + one row per robot step).
std::string trace_csv(const std::vector<TraceRow>& trace);
// The wire messages into a bag folder `dir` (must not exist): satyrr_bag info / export work
// on it. Returns an error text, empty on success.
std::string write_trace_bag(const RunOutput& out, const std::string& dir);

}  // namespace satyrr::experiment
