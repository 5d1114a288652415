#include "hmi_agent.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <satyrr_msgs/wire.hpp>
#include <thread>

#include "satyrr/agent/dds_setup_thread.hpp"
#include "satyrr/agent/process.hpp"
#include "satyrr/agent/status_loop.hpp"
#include "satyrr/common/clock.hpp"
#include "satyrr/hmi_io/simulated_operator_device.hpp"

namespace satyrr::hmi {
namespace {

// The simulated operator drives the simulated pilot (the config allows a goal with the sim
// backend only).
std::unique_ptr<hmi::HmiDevice> make_device(const HmiAgentConfig& c, double period_s) {
  if (c.goal.enabled) {
    return std::make_unique<hmi_io::SimulatedOperatorDevice>(
        hmi_io::make_sim_hmi_device(c.setup, period_s), c.goal, c.setup.core.pilot);
  }
  return hmi_io::make_hmi_device(c.setup, period_s);
}

}  // namespace

HmiAgent::HmiAgent(HmiAgentConfig cfg, agent::AgentOptions options)
    : cfg_(std::move(cfg)),
      options_(std::move(options)),
      id_(agent::make_agent_identity(cfg_.base.loop.rate_hz)) {
  hmi_state_every_ = static_cast<std::uint32_t>(
      std::max(1.0, std::round(cfg_.base.loop.rate_hz / cfg_.op.hmi_state_rate_hz)));
  const ForceFeedbackConfig& ff = cfg_.setup.core.force_feedback;
  feedback_enable_.store(ff.enabled_at_start);
  if (cfg_.input == InputKind::kDevices && ff.renderer != ForceFeedbackConfig::Renderer::kNone) {
    port_pacer_ = PublishPacer(ff.port_rate_hz);
  }
  if (cfg_.input == InputKind::kDevices) {
    device_ = make_device(cfg_, id_.period_s());
    if (cfg_.setup.core.pilot.source == InputSource::kJoystick) {
      joystick_ = std::make_unique<hmi_io::JoystickDevice>(cfg_.setup.joystick_device,
                                                           cfg_.setup.joystick_axes);
    }
  }
  hmi_loop_ = std::make_unique<HmiLoop>(
      HmiLoopConfig{cfg_.input, cfg_.script, cfg_.setup.core, cfg_.op, id_.period_s()},
      device_.get(), joystick_.get());
  if (!cfg_.op.fifo.empty()) fifo_ = std::make_unique<OperatorFifo>(cfg_.op.fifo);
  dds_warnings_ = agent::create_dds_entities(cfg_.base.realtime, [&] {
    // The recording is fed by the edge (its taps), on the edge's participant.
    recording_ = std::make_unique<recorder::AgentRecording>(cfg_.base.recording, "hmi_agent",
                                                            id_.session_id);
    edge_ = std::make_unique<HmiDdsEdge>(cfg_.base.dds, cfg_.base.link, id_, recording_.get());
    recording_->start();
  });
  publish_operator_control(false);
}

HmiAgent::~HmiAgent() {
  if (loop_) loop_->stop();
  edge_.reset();
}

// Loop thread: inputs -> HmiLoop (devices, pipeline, link and arming policy) -> publish.
// Publishing is off the step's critical path by order, not by a publisher thread: the force
// feedback is written to the device inside HmiLoop::step, before the first DDS call; then
// TeleopCommand, the HMI's control output, is written at once (a publisher thread would add
// a wake-up to every command's latency), then HmiState. The DataWriter's mutex is shared
// with Fast DDS's event thread, which runs SCHED_FIFO below the loop, so it is held only for
// that thread's short sends. The writes are best-effort, keep-last 1 over UDPv4, do not
// block, and are held to the loop's no-allocation rule
// (agents_do_not_allocate_in_loop_steps_test).
void HmiAgent::step() {
  const std::int64_t now = mono_now_ns();
  in_.arm_press_mono_ns = arm_press_mono_ns_.load(std::memory_order_relaxed);
  in_.now_realtime_ns = realtime_now_ns();
  in_.feedback_enable = feedback_enable_.load(std::memory_order_relaxed);
  edge_->read_inputs(now, in_);
  const HmiLoopOutput& out = hmi_loop_->step(now, in_);
  const std::int64_t sent_rt = realtime_now_ns();
  edge_->publish_command(out, sent_rt);
  if (++steps_ % hmi_state_every_ == 0)
    edge_->publish_hmi_state(out, estop_.load(std::memory_order_relaxed), sent_rt);
  force_feedback_bookkeeping(out, now);
  link_up_.store(out.link_up, std::memory_order_relaxed);
  last_velocity_cmd_.store(out.setpoint.forward_velocity_mps, std::memory_order_relaxed);
  robot_position_.store(in_.robot.position_m, std::memory_order_relaxed);
  robot_state_seen_.store(in_.robot.safety_state, std::memory_order_relaxed);
  robot_reason_seen_.store(in_.robot.safety_reason, std::memory_order_relaxed);
  robot_faults_seen_.store(in_.robot.device_fault_flags, std::memory_order_relaxed);
}

// Loop thread, after the command: the HMI port's PassivityPort (paced) and the force
// feedback's figures for the summary: latency from the robot's sample to this render (the
// step's realtime stamp; one clock only in loopback or with synchronised clocks), the largest
// rendered force, the lowest observed energy of the HMI port.
void HmiAgent::force_feedback_bookkeeping(const HmiLoopOutput& out, std::int64_t now_mono_ns) {
  const HmiStepOutput& p = out.pipeline;
  const std::int64_t stamp = p.feedback_sample_stamp_realtime_ns;
  if (stamp != 0 && stamp != last_ff_stamp_ && p.feedback_ramp > 0.0) {
    ff_latency_ns_.record(std::max<std::int64_t>(0, in_.now_realtime_ns - stamp));
  }
  last_ff_stamp_ = stamp;
  ff_max_abs_force_n_ = std::max(ff_max_abs_force_n_, std::abs(p.feedback_force_n));
  ff_min_observed_energy_j_ = std::min(ff_min_observed_energy_j_, p.port.observed_energy_j);
  if (p.passivity_scale < 1.0) ++ff_dissipating_steps_;
  ff_max_abs_scaled_n_ = std::max(ff_max_abs_scaled_n_, std::abs(p.feedback_scaled_n));
  if (p.feedback_ramp >= 1.0) {
    const double e = p.feedback_force_n - p.feedback_scaled_n;
    ff_tracking_sq_sum_ += e * e;
    ++ff_tracking_steps_;
  }
  ff_port_ = p.port;
  if (port_pacer_.due(now_mono_ns)) edge_->publish_port(out, in_.now_realtime_ns);
}

// Status thread.
void HmiAgent::publish_operator_control(bool session_ended) {
  edge_->publish_operator_control(estop_.load(std::memory_order_relaxed), estop_reset_count_,
                                  enable_count_, session_ended);
  ++operator_controls_sent_;
}

void HmiAgent::handle_operator_words() {
  if (!fifo_) return;
  for (const auto& w : fifo_->poll()) {
    if (w == "arm") {
      arm_press_mono_ns_.store(mono_now_ns());
      arms_sent_.fetch_add(1);
    } else if (w == "estop") {
      estop_.store(true);
      publish_operator_control(false);
    } else if (w == "reset") {
      estop_.store(false);
      ++estop_reset_count_;
      publish_operator_control(false);
    } else if (w == "enable") {  // start balancing (a real-motor robot never does by itself)
      ++enable_count_;
      publish_operator_control(false);
    } else if (w == "feedback_on" || w == "feedback_off") {  // force feedback: ramps in / out
      feedback_enable_.store(w == "feedback_on");
    } else {
      std::fprintf(stderr,
                   "hmi_agent: operator FIFO: unknown command '%s' (arm, estop, reset, enable, "
                   "feedback_on, feedback_off)\n",
                   w.c_str());
    }
  }
}

// The robot leaves TELEOPERATED on the session end. Its RobotState saying so can arrive after
// the acknowledgement (the state link may be slower than the ACKNACK that came first), so the
// loop keeps reading for at most `timeout_ns` until the robot is no longer driven: the summary
// then reports what the robot did with the end, not its state before.
void HmiAgent::wait_robot_released(std::int64_t timeout_ns) {
  const std::int64_t until = mono_now_ns() + timeout_ns;
  const auto driven = [this] {
    const auto s = robot_state_seen_.load(std::memory_order_relaxed);
    return s == static_cast<std::uint32_t>(satyrr::wire::SAFETY_STATE_TELEOPERATED) ||
           s == static_cast<std::uint32_t>(satyrr::wire::SAFETY_STATE_DEGRADED);
  };
  while (driven() && mono_now_ns() < until)
    std::this_thread::sleep_for(std::chrono::milliseconds(2));
}

int HmiAgent::run() {
  loop_ = std::make_unique<agent::LoopThread>(id_.period_ns, cfg_.base.realtime,
                                              [this](std::uint64_t, std::int64_t) { step(); });
  loop_->start();
  for (const auto& w : dds_warnings_) std::fprintf(stderr, "hmi_agent: warning: %s\n", w.c_str());
  if (!recording_->warning().empty())
    std::fprintf(stderr, "hmi_agent: warning: %s\n", recording_->warning().c_str());
  if (recording_->recording())
    std::fprintf(stderr, "hmi_agent: recording into %s\n", recording_->bag_dir().c_str());
  for (const auto& w : loop_->realtime_warnings())
    std::fprintf(stderr, "hmi_agent: warning: %s\n", w.c_str());

  // The check-in beat: the operator's words first (an e-stop goes out at once), then the
  // periodic OperatorControl the robot needs at least every safety.operator_checkin_timeout_s.
  const agent::StatusBeat checkin{cfg_.op.checkin_period_s, [&] {
                                    handle_operator_words();
                                    publish_operator_control(false);
                                  }};
  agent::run_status_loop(
      cfg_.base.loop, options_, *loop_, mono_now_ns(),
      [&] {
        edge_->publish_link_stats();
        return status_line();
      },
      checkin);
  // Announce the end of this session so control can pass to another HMI at once.
  publish_operator_control(true);
  edge_->wait_operator_control_acknowledged(200'000'000);
  wait_robot_released(500'000'000);
  loop_->stop();
  edge_->close();  // no listener callbacks after this: the monitor's final summaries are exact
  if (recording_->recording()) std::fprintf(stderr, "hmi_agent: %s\n", recording_->stop().c_str());
  print_summary();
  return agent::kExitOk;
}

}  // namespace satyrr::hmi
