#include "satyrr/experiment/experiment_run.hpp"

#include <fcntl.h>
#include <satyrr_msgs/HmiStatePubSubTypes.h>
#include <satyrr_msgs/OperatorControlPubSubTypes.h>
#include <satyrr_msgs/RobotStatePubSubTypes.h>
#include <satyrr_msgs/TeleopCommandPubSubTypes.h>
#include <satyrr_msgs/wire.hpp>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <memory>
#include <optional>
#include <stdexcept>
#include <system_error>

#include "hmi_agent_config.hpp"
#include "robot_config.hpp"
#include "satyrr/robot/core/robot_core.hpp"
#include "robot_dds_edge.hpp"
#include "robot_state_fill.hpp"
#include "hmi_wire_convert.hpp"
#include "robot_devices.hpp"
#include "satyrr/common/unique_fd.hpp"
#include "satyrr/experiment/run_judge.hpp"
#include "satyrr/hmi/loop/hmi_loop.hpp"
#include "satyrr/hmi_sim/operator_model.hpp"
#include "satyrr/hmi_io/hmi_setup.hpp"
#include "satyrr/hmi_io/joystick.hpp"
#include "satyrr/robot/loop/robot_loop.hpp"
#include "wire_codec.hpp"

namespace satyrr::experiment {
namespace msg = satyrr::wire;

const char* to_string(InputDevice d) noexcept { return d == InputDevice::kHmi ? "hmi" : "joystick"; }
const char* to_string(Mapping m) noexcept { return m == Mapping::kVelocity ? "velocity" : "acceleration"; }

namespace {

constexpr std::int64_t kOriginNs = 1'000'000'000;
constexpr std::uint64_t kHmiSession = 0xE1E1E1E1ULL;
constexpr double kGravity = 9.81;
constexpr double kArmTimeoutS = 10.0;

void header(msg::StreamHeader& h, std::uint64_t session, std::uint32_t seq, std::int64_t now_ns) {
  h.session_id(session);
  h.seq(seq);
  h.sample_stamp_realtime_ns(now_ns);
  h.send_stamp_realtime_ns(now_ns);
}

void scale_velocity_gains(hmi::PilotProfile& p, double k) {
  if (k == 1.0) return;
  hmi::TwoSlopeMap& v = p.velocity;
  v.slope_1 *= k;
  v.slope_2 *= k;
  v.output_max = std::min(v.output_max * k, 1.4);
  v.c_swp = v.slope_1 * (v.switch_point - v.dead_band);
  // Continuity at input_max with the capped top: the second slope follows.
  v.slope_2 = (v.output_max - v.c_swp) / (v.input_max - v.switch_point);
  p.validate();
}

// Linux joystick events (8 bytes: u32 time_ms, s16 value, u8 type, u8 number) into a pipe.
class JoystickPipe {
 public:
  JoystickPipe() {
    int fds[2];
    if (::pipe2(fds, O_NONBLOCK | O_CLOEXEC) != 0) throw std::system_error(errno, std::generic_category(), "pipe2");
    read_fd_ = fds[0];
    write_.reset(fds[1]);
  }
  int take_read_fd() { return read_fd_; }
  void axis(int number, double value, bool init) noexcept {
    const auto v = static_cast<std::int16_t>(std::lround(std::clamp(value, -1.0, 1.0) * 32767.0));
    std::uint8_t e[8] = {};
    const std::uint32_t t = time_ms_++;
    std::memcpy(e, &t, 4);
    std::memcpy(e + 4, &v, 2);
    e[6] = static_cast<std::uint8_t>(0x02 | (init ? 0x80 : 0x00));
    e[7] = static_cast<std::uint8_t>(number);
    [[maybe_unused]] const ssize_t n = ::write(write_.get(), e, sizeof e);
  }

 private:
  int read_fd_ = -1;
  UniqueFd write_;
  std::uint32_t time_ms_ = 0;
};

}  // namespace

RunOutput run_course(const RunSpec& spec) {
  RunOutput out;
  RunResult& res = out.result;
  res.combination = spec.combination;
  res.run = spec.run;
  res.seed = spec.seed;

  // Robot side: robot_agent's configuration, its devices (frame level), its step core.
  robot::RobotAgentConfig rcfg = robot::load_robot_agent_config(spec.robot_config);
  rcfg.sim.integration_rate_hz = spec.plant_integration_rate_hz;
  rcfg.sim.seed = spec.seed;
  rcfg.sim_bus.seed = spec.seed + 1;
  if (spec.actuation_delay_s >= 0.0) rcfg.sim.actuation_delay_s = spec.actuation_delay_s;
  if (spec.wheel_coulomb_friction_nm >= 0.0) rcfg.sim.wheel_coulomb_friction_nm = spec.wheel_coulomb_friction_nm;
  rcfg.devices.sim_lock_step = true;
  robot::RobotDevices devices(rcfg, kOriginNs);
  robot::sim::SimulatedRobot& sim = *devices.simulation();
  const robot::LoopPeriod period = robot::loop_period_from_rate(rcfg.base.loop.rate_hz);
  robot::RobotLoop<robot::core::RobotCore> rloop(devices, period, rcfg.control, rcfg.safety, robot::safety::EstopLatch{}, false);
  devices.motors().enable();

  // HMI side: hmi_agent's configuration with the run's pilot profile, input and mapping.
  hmi::HmiAgentConfig hcfg = hmi::load_hmi_agent_config(spec.hmi_config, {"pilot_file=" + spec.pilot_profile});
  hmi::PilotProfile& profile = hcfg.setup.core.pilot;
  profile.mapping = spec.mapping == Mapping::kVelocity ? hmi::MappingMode::kVelocity : hmi::MappingMode::kAcceleration;
  profile.source = spec.input == InputDevice::kHmi ? hmi::InputSource::kTorso : hmi::InputSource::kJoystick;
  scale_velocity_gains(profile, spec.gain_scale);
  const PilotParams pilot_params = vary_for_run(spec.pilot, spec.seed);
  hmi_sim::PilotBodyParams body;
  body.reaction_lag_s = pilot_params.reaction_lag_s;
  body.lean_bandwidth_hz = pilot_params.lean_bandwidth_hz;
  body.twist_bandwidth_hz = pilot_params.twist_bandwidth_hz;
  const double hmi_period_s = 0.001;
  hmi_io::SimHmiDevice hmi_device(hcfg.setup.core, body, hmi_sim::PilotScript{}.then(0.0, 0.0), hmi_period_s);
  std::optional<JoystickPipe> js_pipe;
  std::optional<hmi_io::JoystickDevice> joystick;
  if (spec.input == InputDevice::kJoystick) {
    js_pipe.emplace();
    joystick.emplace(js_pipe->take_read_fd(), hcfg.setup.joystick_axes);
    js_pipe->axis(hcfg.setup.joystick_axes.axis_px, 0.0, true);
    js_pipe->axis(hcfg.setup.joystick_axes.axis_gamma, 0.0, true);
  }
  hcfg.op.auto_arm = true;
  hmi::HmiLoop hloop(hmi::HmiLoopConfig{hmi::InputKind::kDevices, hcfg.script, hcfg.setup.core, hcfg.op, hmi_period_s},
                     &hmi_device, joystick ? &*joystick : nullptr);

  // The link.
  TransportModel to_robot_cmd(spec.transport, spec.seed * 3 + 11);
  TransportModel to_robot_op(spec.transport, spec.seed * 3 + 12);
  TransportModel to_hmi(spec.transport, spec.seed * 3 + 13);
  WireCodec<msg::TeleopCommandPubSubType, msg::TeleopCommand> cmd_codec;
  WireCodec<msg::OperatorControlPubSubType, msg::OperatorControl> op_codec;
  WireCodec<msg::RobotStatePubSubType, msg::RobotState> state_codec;
  WireCodec<msg::HmiStatePubSubType, msg::HmiState> hmi_state_codec;
  msg::TeleopCommand cmd_msg, cmd_rx;
  msg::OperatorControl op_msg, op_rx;
  msg::RobotState state_msg, state_rx;
  msg::HmiState hmi_state_msg;
  std::uint32_t cmd_seq = 0, op_seq = 0, state_seq = 0, hmi_state_seq = 0;
  WriterId hmi_writer;
  hmi_writer.guid[0] = 0xE1;
  hmi_writer.guid[15] = 1;
  WriterId hmi_op_writer = hmi_writer;
  hmi_op_writer.guid[15] = 2;

  hmi::HmiLoopInput hin;
  std::optional<PilotModel> pilot;
  std::optional<RunJudge> judge;
  const double js_px_max = profile.mapping == hmi::MappingMode::kVelocity ? profile.velocity.input_max : profile.tilt.input_max;
  double stick_fwd = 0.0, stick_twist = 0.0;
  double lean_target = 0.0, twist_target = 0.0;
  PilotWish wish{};
  const hmi::TiltMap& tilt_map = profile.tilt;
  const double top_speed = rcfg.control.reference.top_speed_mps;

  std::int64_t t_ns = 0;  // harness time since start
  std::int64_t next_hmi_ns = 0, next_robot_ns = 0, next_op_ns = 0, next_hmi_state_ns = 0;
  const std::int64_t hmi_period_ns = 1'000'000;
  const std::int64_t op_period_ns = static_cast<std::int64_t>(std::llround(hcfg.op.checkin_period_s * 1e9));
  double armed_s = -1.0;
  double x_at_go = 0.0, min_x_after_go = 1e9;
  bool left_start = false;
  double prev_truth_x = 0.0, prev_truth_y = 0.0, prev_est_x = 0.0, odo_x = 0.0, odo_y = 0.0;
  bool have_prev = false;
  std::vector<double> stand_x;
  const bool stand_only = spec.stand_still_s > 0.0;
  if (spec.keep_trace) out.trace.reserve(40000);
  auto record_wire = [&](int topic, std::span<const std::uint8_t> bytes, std::int64_t stamp_ns) {
    if (!spec.keep_trace) return;
    out.wire.emplace_back(topic, std::vector<std::uint8_t>(bytes.begin(), bytes.end()));
    out.wire_stamp_ns.push_back(stamp_ns);
  };

  const robot::sim::Plant& plant = sim.plant();
  while (true) {
    const bool robot_turn = next_robot_ns <= next_hmi_ns;
    t_ns = robot_turn ? next_robot_ns : next_hmi_ns;
    const std::int64_t now = kOriginNs + t_ns;
    const double t_s = static_cast<double>(t_ns) * 1e-9;
    const double run_t = armed_s >= 0.0 ? t_s - armed_s : 0.0;
    if (robot_turn) {
      // Disturbance.
      if (spec.push_force_n != 0.0 && armed_s >= 0.0) {
        sim.plant().set_external_body_force(run_t >= spec.push_from_s && run_t < spec.push_until_s ? spec.push_force_n : 0.0);
      }
      rloop.step(now, now, [&](robot::RobotLoopInputs& in) noexcept {
        std::span<const std::uint8_t> bytes;
        while (to_robot_cmd.receive(t_ns, bytes)) {
          if (!cmd_codec.decode(bytes, cmd_rx)) continue;
          robot::CommandSample& c = in.command;
          c.session_id = cmd_rx.header().session_id();
          c.seq = cmd_rx.header().seq();
          c.sample_stamp_realtime_ns = cmd_rx.header().sample_stamp_realtime_ns();
          c.send_stamp_realtime_ns = cmd_rx.header().send_stamp_realtime_ns();
          c.receive_stamp_realtime_ns = now;
          c.receive_mono_ns = now;
          c.writer = hmi_writer;
          c.setpoint = robot::to_setpoint(cmd_rx);
          in.command_present = true;
        }
        while (to_robot_op.receive(t_ns, bytes)) {
          if (!op_codec.decode(bytes, op_rx)) continue;
          in.operator_present = true;
          in.operator_sample = robot::to_operator_sample(op_rx);
          in.operator_sample.writer = hmi_op_writer;
          in.operator_sample.receive_mono_ns = now;
          in.checkin_present = true;
          in.checkin = {op_rx.header().session_id(), now};
        }
      });
      const robot::RobotStepOutput& ro = rloop.output();
      const auto& est = ro.control.estimate;
      // RobotState, as robot_agent's DDS edge fills it (the fields the HMI and the bag use).
      header(state_msg.header(), 0xB0B0ULL, ++state_seq, now);
      robot::fill_robot_state(ro, state_msg);
      state_msg.motors_damped(ro.safety.motor_mode != robot::safety::MotorMode::kBalancing);
      const auto sbytes = state_codec.encode(state_msg);
      to_hmi.send(t_ns, sbytes);
      ++out.states_sent;
      record_wire(2, sbytes, now);

      if (armed_s < 0.0 && ro.safety.state == robot::safety::SafetyState::kTeleoperated) {
        armed_s = t_s;
        out.go_s = spec.course.countdown_s;
        pilot.emplace(spec.course, pilot_params, out.go_s, spec.seed * 7 + 5);
        judge.emplace(spec.course, out.go_s);
      }
      const robot::sim::PlantState truth = plant.state();
      // Path lengths (true and odometry), from the go signal to the line.
      if (have_prev && judge && judge->state().phase == RunPhase::kRunning) {
        res.path_length_m += std::hypot(truth.pos_x_m - prev_truth_x, truth.pos_y_m - prev_truth_y);
        res.odometry_length_m += std::abs(est.x_m - prev_est_x);
      }
      odo_x += (est.x_m - prev_est_x) * std::cos(est.yaw_rad);
      odo_y += (est.x_m - prev_est_x) * std::sin(est.yaw_rad);
      prev_truth_x = truth.pos_x_m;
      prev_truth_y = truth.pos_y_m;
      prev_est_x = est.x_m;
      have_prev = true;

      if (judge) {
        const bool fallen = ro.control.fallen || plant.ground_contact();
        const JudgeState& js = judge->step({run_t, truth.pos_x_m, truth.pos_y_m, truth.pitch_rad, fallen});
        if (!stand_only) {
          res.max_pitch_rad = std::max(res.max_pitch_rad, std::abs(truth.pitch_rad));
          if (js.phase == RunPhase::kRunning || js.phase == RunPhase::kSettling) {
            if (!left_start) {
              x_at_go = truth.pos_x_m;
              left_start = true;
            }
            if (truth.pos_x_m - x_at_go < 0.2) min_x_after_go = std::min(min_x_after_go, truth.pos_x_m - x_at_go);
          }
          // Top speed on the course (go to line; the brake after the line overshoots the wheel)
          // and what bound it at that moment.
          if (js.phase == RunPhase::kRunning && std::abs(truth.xd_mps) > res.max_speed_mps) {
            res.max_speed_mps = std::abs(truth.xd_mps);
            const bool mapping_bound =
                profile.mapping == hmi::MappingMode::kVelocity
                    ? std::abs(cmd_rx.forward_velocity_mps()) >= 0.98 * profile.velocity.output_max
                    : std::abs(cmd_rx.tilt_des_rad()) >= 0.98 * tilt_map.output_max;
            res.speed_bound = ro.control.reference.speed_capped || std::abs(ro.control.reference.xd_mps) >= 0.98 * top_speed
                                  ? SpeedBound::kCap
                              : ro.control.speed_limited ? SpeedBound::kMotor
                              : mapping_bound            ? SpeedBound::kMapping
                                                         : SpeedBound::kPilot;
          }
        }
        if (spec.keep_trace) {
          TraceRow r;
          r.t_s = run_t;
          r.x_m = truth.pos_x_m;
          r.y_m = truth.pos_y_m;
          r.yaw_rad = truth.yaw_rad;
          r.pitch_rad = truth.pitch_rad;
          r.speed_mps = truth.xd_mps;
          r.odo_x_m = odo_x;
          r.odo_y_m = odo_y;
          r.est_x_m = est.x_m;
          r.est_speed_mps = est.xd_mps;
          r.est_pitch_rad = est.pitch_rad;
          r.des_x_m = ro.control.reference.x_m;
          r.des_speed_mps = ro.control.reference.xd_mps;
          r.des_tilt_rad = ro.control.reference.tilt_rad;
          r.des_yaw_rate_radps = ro.control.reference.yaw_rate_radps;
          r.wheel_torque_l_nm = ro.control.wheel_torque_nm[0];
          r.wheel_torque_r_nm = ro.control.wheel_torque_nm[1];
          r.hip_torque_l_nm = ro.control.hip_torque_nm[0];
          r.hip_torque_r_nm = ro.control.hip_torque_nm[1];
          const hmi::HmiStepOutput& po = hloop.output().pipeline;
          r.pilot_cop_x_m = po.cop_x_m;
          r.pilot_lean_m = po.torso_px_m;
          r.pilot_twist_rad = po.torso_gamma_rad;
          r.theta_h_rad = po.theta_h_rad;
          r.cmd_speed_mps = cmd_rx.forward_velocity_mps();
          r.cmd_yaw_rate_radps = cmd_rx.yaw_rate_radps();
          r.cmd_tilt_rad = cmd_rx.tilt_des_rad();
          r.wish_speed_mps = wish.speed_mps;
          r.wish_yaw_rate_radps = wish.yaw_rate_radps;
          r.safety_state = static_cast<int>(ro.safety.state);
          out.trace.push_back(r);
        }
        if (stand_only && run_t > 0.4 * spec.stand_still_s) stand_x.push_back(est.x_m);
        if (stand_only ? run_t >= spec.stand_still_s : judge->done()) break;
      } else if (t_s > kArmTimeoutS) {
        res.failure = Failure::kTimeout;
        break;
      }
      next_robot_ns += period.period_ns;
    } else {
      // HMI step: the newest RobotState, the pilot, the HMI loop, then the command out.
      std::span<const std::uint8_t> bytes;
      while (to_hmi.receive(t_ns, bytes)) {
        if (!state_codec.decode(bytes, state_rx)) continue;
        hin.robot = hmi::to_robot_state_sample(state_rx, now);
        ++hin.robot_samples;
      }
      hin.now_realtime_ns = now;
      if (pilot && !stand_only) {
        if (spec.lean_offset) pilot->set_lean_offset_m(spec.lean_offset(run_t, hloop.output().pipeline.actuator_force_n));
        const robot::sim::PlantState truth = plant.state();
        wish = pilot->step({run_t, truth.pos_x_m, truth.pos_y_m, truth.yaw_rad, truth.xd_mps, truth.yaw_rate_radps});
        // The wish through the inverse of the pilot's own mapping.
        double lean = 0.0, twist = 0.0;
        if (wish.go) {
          if (profile.mapping == hmi::MappingMode::kVelocity) {
            lean = wish.speed_mps == 0.0 ? 0.0 : hmi_sim::invert_two_slope(profile.velocity, wish.speed_mps);
          } else {
            const double tilt_r = pilot_params.speed_gain_per_s * (wish.speed_mps - wish.seen_speed_mps) / kGravity;
            lean = profile.pivot_height_m * std::tan(hmi_sim::invert_tilt(tilt_map, tilt_r));
          }
          twist = wish.yaw_rate_radps == 0.0 ? 0.0 : hmi_sim::invert_two_slope(profile.yaw, wish.yaw_rate_radps);
        }
        if (spec.input == InputDevice::kHmi) {
          pilot->limit_and_perturb(lean, twist);
          lean_target = lean;
          twist_target = twist;
          hmi_device.pilot().set_target_override({lean_target, twist_target, true});
        } else {
          // The stick: deflection = input / the mapping's full-scale input, through the hand's lag.
          double fwd = profile.mapping == hmi::MappingMode::kVelocity
                           ? lean / js_px_max
                           : std::atan2(lean, profile.pivot_height_m) / js_px_max;
          double tw = twist / profile.yaw.input_max;
          pilot->limit_and_perturb(fwd, tw);
          const double a = hmi_period_s / (pilot_params.hand_lag_s + hmi_period_s);
          stick_fwd += a * (fwd - stick_fwd);
          stick_twist += a * (tw - stick_twist);
          const hmi_io::JoystickAxes& ax = hcfg.setup.joystick_axes;
          js_pipe->axis(ax.axis_px, ax.invert_px ? -stick_fwd : stick_fwd, false);
          js_pipe->axis(ax.axis_gamma, ax.invert_gamma ? -stick_twist : stick_twist, false);
        }
      }
      const hmi::HmiLoopOutput& ho = hloop.step(now, hin);
      // TeleopCommand, as hmi_agent's edge fills it.
      header(cmd_msg.header(), kHmiSession, ++cmd_seq, now);
      hmi::to_msg(ho, cmd_msg);
      const auto cbytes = cmd_codec.encode(cmd_msg);
      to_robot_cmd.send(t_ns, cbytes);
      record_wire(0, cbytes, now);
      if (t_ns >= next_op_ns) {
        header(op_msg.header(), kHmiSession, ++op_seq, now);
        op_msg.estop(false);
        const auto obytes = op_codec.encode(op_msg);
        to_robot_op.send(t_ns, obytes);
        record_wire(1, obytes, now);
        next_op_ns += op_period_ns;
      }
      if (spec.keep_trace && t_ns >= next_hmi_state_ns) {
        const hmi::HmiStepOutput& po = ho.pipeline;
        header(hmi_state_msg.header(), kHmiSession, ++hmi_state_seq, now);
        hmi::to_msg(po, hmi_state_msg);
        hmi_state_msg.stop_reason(static_cast<msg::HmiStopReason>(ho.stop_reason));
        hmi_state_msg.link_up(ho.link_up);
        record_wire(3, hmi_state_codec.encode(hmi_state_msg), now);
        next_hmi_state_ns += static_cast<std::int64_t>(std::llround(1e9 / hcfg.op.hmi_state_rate_hz));
      }
      next_hmi_ns += hmi_period_ns;
    }
  }
  (void)lean_target;
  (void)twist_target;
  out.simulated_s = static_cast<double>(t_ns) * 1e-9;
  out.commands_sent = to_robot_cmd.sent();
  out.commands_lost = to_robot_cmd.lost();
  if (judge) {
    const JudgeState& js = judge->state();
    res.success = judge->succeeded();
    res.failure = js.failure;
    res.completion_time_s = js.completion_time_s;
    res.min_cone_clearance_m = js.min_cone_clearance_m;
    out.cone_sides = js.passed_side;
  }
  res.initial_backward_m = left_start ? std::max(0.0, -min_x_after_go) : 0.0;
  if (!stand_x.empty()) {
    const auto [lo, hi] = std::minmax_element(stand_x.begin(), stand_x.end());
    out.standing_amplitude_m = 0.5 * (*hi - *lo);
  }
  return out;
}

}  // namespace satyrr::experiment
