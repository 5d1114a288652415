#include "robot_agent.hpp"

#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <thread>

#include "satyrr/agent/dds_setup_thread.hpp"
#include "satyrr/agent/process.hpp"
#include "satyrr/agent/status_loop.hpp"
#include "satyrr/common/clock.hpp"
#include "satyrr/robot/safety/device_fault_flags.hpp"

namespace satyrr::robot {

RobotAgent::RobotAgent(RobotAgentConfig cfg, agent::AgentOptions options)
    : cfg_(std::move(cfg)),
      options_(std::move(options)),
      id_(agent::make_agent_identity(cfg_.base.loop.rate_hz)),
      ff_pacer_(cfg_.force_feedback.enabled ? cfg_.force_feedback.rate_hz : 0.0) {
  // E-stop latch: restored before anything can move.
  std::string latch_file = cfg_.safety.latch_file;
  if (!options_.state_dir.empty()) {
    latch_file =
        (std::filesystem::path(options_.state_dir) / std::filesystem::path(latch_file).filename())
            .string();
  }
  latch_store_ = std::make_unique<persistence::FileEstopLatchStore>(latch_file);
  const persistence::LatchLoadResult latch = latch_store_->load();
  // Restart is not re-enable: a run marker left behind means the last run did not end cleanly.
  run_marker_ =
      std::make_unique<persistence::RunMarker>(persistence::RunMarker::path_for_latch(latch_file));
  const bool unclean = run_marker_->present();
  const safety::SupervisorStart start =
      persistence::supervisor_start(latch, cfg_.safety.latch_store_required, unclean);
  if (latch.status == persistence::LatchLoadStatus::kCorrupt) {
    std::fprintf(stderr, "robot_agent: e-stop latch %s unreadable (%s): starting e-stopped\n",
                 latch_file.c_str(), latch.detail.c_str());
  } else if (start.reason == safety::SafetyReason::kLatchStoreMissing) {
    std::fprintf(stderr,
                 "robot_agent: e-stop latch %s missing (safety.latch_store_required): starting "
                 "e-stopped (local "
                 "reset needed)\n",
                 latch_file.c_str());
  } else if (unclean) {
    std::fprintf(
        stderr,
        "robot_agent: %s found: the last run did not exit cleanly; starting e-stopped (local reset "
        "needed)\n",
        run_marker_->path().c_str());
  } else if (start.latch.latched()) {
    std::fprintf(stderr, "robot_agent: e-stop latch %s restored: starting e-stopped\n",
                 latch_file.c_str());
  }
  latch_saver_ = std::make_unique<persistence::EstopLatchSaver>(*latch_store_);
  // The store must be writable before anything may arm (a failed save refuses arming; the
  // status thread retries). The start latch is written as it is (a rewrite_store start is
  // saved again by the first poll with its version).
  if (cfg_.safety.latch_store_required) {
    std::string error;
    if (!latch_saver_->probe(start.latch, &error)) {
      std::fprintf(stderr,
                   "robot_agent: cannot save the e-stop latch: %s: arming refused until it can\n",
                   error.c_str());
    }
    latch_save_failed_.store(latch_saver_->failed(), std::memory_order_relaxed);
  }
  devices_ = std::make_unique<RobotDevices>(cfg_, id_.start_mono_ns);
  robot_loop_ = std::make_unique<RobotLoop<core::RobotCore>>(
      *devices_, LoopPeriod{id_.period_ns, id_.period_s()}, cfg_.control, cfg_.safety, start);
  devices_->motors().enable();
  dds_warnings_ = agent::create_dds_entities(cfg_.base.realtime, [&] {
    // The recording is fed by the edge (its taps), on the edge's participant.
    recording_ = std::make_unique<recorder::AgentRecording>(cfg_.base.recording, "robot_agent",
                                                            id_.session_id);
    edge_ = std::make_unique<RobotDdsEdge>(cfg_.base.dds, cfg_.base.link, id_.session_id,
                                           id_.start_realtime_ns, recording_.get());
    edge_->set_limits(cfg_.control.reference);
    recording_->start();
  });
}

RobotAgent::~RobotAgent() {
  if (loop_) loop_->stop();
  edge_.reset();  // no listener callbacks after this
  if (devices_) devices_->motors().disable();
}

// Loop thread: RobotLoop with the DDS edge's newest inputs (read after the devices, as the
// loop's contract says), then RobotState.
// Publishing is off the step's critical path by order, not by a publisher thread: the step
// begins, at its deadline, with the motors' cycle (the command computed in the previous step
// goes out, the reading comes in), then computes the next command; RobotState is written
// last, so the DataWriter's mutex, which Fast DDS's event thread (SCHED_FIFO below the loop)
// also takes, can delay only the RobotState write, never the motors' cycle (unless the write
// overran the whole period, which the loop counts as an overrun). The write is
// best-effort, keep-last 1 over UDPv4, does not block, and is held to the loop's
// no-allocation rule (agents_do_not_allocate_in_loop_steps_test).
void RobotAgent::step(std::int64_t deadline_mono_ns) {
  const std::int64_t now = mono_now_ns();
  robot_loop_->step(now, deadline_mono_ns, [&](RobotLoopInputs& in) noexcept {
    edge_->read_inputs(now, in);
    in.local_estop = local_estop_.load(std::memory_order_relaxed);
    in.local_reset = local_reset_.exchange(false, std::memory_order_relaxed);
    in.shutdown = shutdown_.load(std::memory_order_relaxed);
    in.latch_save_failed = latch_save_failed_.load(std::memory_order_relaxed);
  });
  edge_->set_control(robot_loop_->output().safety.control);
  update_telemetry();
  edge_->publish_state(robot_loop_->output(), telemetry_, loop_->overruns());
  force_feedback_step(now);
}

// Loop thread, after RobotState: the robot's port of the passivity network at every step
// (effort: the disturbance estimate, flow: the velocity reference the controller follows;
// observe only, FORCE_FEEDBACK.md), ForceFeedback and PassivityPort at force_feedback.rate_hz.
void RobotAgent::force_feedback_step(std::int64_t now_mono_ns) {
  if (!cfg_.force_feedback.enabled) return;
  const RobotStepOutput& out = robot_loop_->output();
  const auto& d = out.control.disturbance;
  const bool valid =
      d.valid && out.safety.motor_mode == safety::MotorMode::kBalancing && !out.control.fallen;
  agent::PeerPortReport hmi;
  if (edge_->read_hmi_port(hmi)) robot_port_.on_remote(hmi.session_id, hmi.energy_in_j);
  const double effort = valid ? d.body_force_n : 0.0;
  const double flow = valid ? out.control.reference.xd_mps : 0.0;
  robot_port_.step(effort, flow, false, id_.period_s());
  if (!ff_pacer_.due(now_mono_ns)) return;
  // The sample time: the step's device reading, on the realtime clock of this host.
  const std::int64_t sample_rt = id_.start_realtime_ns + (now_mono_ns - id_.start_mono_ns);
  edge_->publish_force_feedback(valid, effort, sample_rt);
  edge_->publish_port({valid, effort, flow, 0, 0.0}, robot_port_.energies(), sample_rt);
  port_slot_.write(robot_port_.energies());
  ++ff_published_;
}

void RobotAgent::update_telemetry() {
  const RobotStepOutput& out = robot_loop_->output();
  const MotorSetReading& motors = robot_loop_->core_input().motors;
  const auto& est = out.control.estimate;
  const auto& so = out.safety;
  const auto state = static_cast<std::uint32_t>(so.state);
  telemetry_.loop_time_ns = mono_now_ns() - id_.start_mono_ns;
  if (state != last_state_) {
    transitions_.push(
        {telemetry_.loop_time_ns, state, static_cast<std::uint32_t>(so.reason), est.xd_mps});
    last_state_ = state;
  }
  telemetry_.safety_state = state;
  telemetry_.safety_reason = static_cast<std::uint32_t>(so.reason);
  telemetry_.command_status = static_cast<std::uint32_t>(so.command_status);
  telemetry_.motors_damped = so.motor_mode == safety::MotorMode::kDamped;
  telemetry_.estimate_valid = est.valid;
  telemetry_.pitch_rad = est.pitch_rad;
  telemetry_.velocity_mps = est.xd_mps;
  telemetry_.velocity_des_mps = out.control.reference.xd_mps;
  telemetry_.position_m = est.x_m;
  telemetry_.yaw_rad = est.yaw_rad;
  if (est.valid)
    telemetry_.max_abs_pitch_rad = std::max(telemetry_.max_abs_pitch_rad, std::abs(est.pitch_rad));
  if (const auto* sim = devices_->simulation()) {
    telemetry_.max_abs_true_pitch_rad =
        std::max(telemetry_.max_abs_true_pitch_rad, std::abs(sim->truth().pitch_rad));
  }
  telemetry_.fell = telemetry_.fell || out.control.fallen;
  telemetry_.fell_balancing =
      telemetry_.fell_balancing ||
      (out.control.fallen && so.motor_mode == safety::MotorMode::kBalancing);
  telemetry_.height_m = est.height_m;
  const DeviceStatus imu = robot_loop_->imu_status();
  const std::uint32_t imu_bits = imu == DeviceStatus::kFault      ? safety::kFaultImuDeviceFault
                                 : imu == DeviceStatus::kDegraded ? safety::kFaultImuDeviceDegraded
                                                                  : 0u;
  telemetry_.device_faults =
      safety::device_fault_flags(so.fault_flags, motors.motor_faults, motors.bus_faults, imu_bits);
  telemetry_.controller_session_id = so.controller_session_id;
  telemetry_.rejected_foreign_commands =
      so.counters.rejected_foreign_commands + robot_loop_->inputs().link.rx.foreign_session;
  const link::StreamStats& rx = robot_loop_->inputs().link.rx;
  telemetry_.rejected_foreign_writer =
      so.counters.rejected_foreign_writer + rx.foreign_writer + edge_->rejected_foreign_writer();
  telemetry_.rejected_implausible_seq = rx.implausible_seq;
  telemetry_.rejected_operator_control = edge_->rejected_operator_control() +
                                         robot_loop_->estop_mapping().authority().refused_resets();
  telemetry_.rejected_link_stats = edge_->rejected_link_stats();
  telemetry_.latch = so.latch;
  telemetry_.latch_version = so.latch_version;
  telemetry_slot_.write(telemetry_);
}

// Status thread: the local e-stop input (file I/O never happens in the loop).
void RobotAgent::poll_local_estop() {
  const std::string& f = cfg_.devices.local_estop_file;
  if (f.empty()) return;
  std::error_code ec;
  local_estop_.store(std::filesystem::exists(f, ec), std::memory_order_relaxed);
  const std::string reset = f + ".reset";
  if (std::filesystem::exists(reset, ec)) {
    std::filesystem::remove(reset, ec);
    local_reset_.store(true, std::memory_order_relaxed);
  }
}

int RobotAgent::run() {
  loop_ = std::make_unique<agent::LoopThread>(
      id_.period_ns, cfg_.base.realtime,
      [this](std::uint64_t, std::int64_t deadline) { step(deadline); });
  // From here on the motors may balance: only a clean exit below removes the marker.
  std::string marker_error;
  if (!run_marker_->write(&marker_error)) {
    // A crash could then not be told from a clean exit: treated as a store that cannot save.
    std::fprintf(stderr, "robot_agent: cannot write the run marker: %s\n", marker_error.c_str());
    marker_failed_ = true;
    latch_save_failed_.store(true, std::memory_order_relaxed);
  }
  loop_->start();
  for (const auto& w : dds_warnings_) std::fprintf(stderr, "robot_agent: warning: %s\n", w.c_str());
  if (!recording_->warning().empty())
    std::fprintf(stderr, "robot_agent: warning: %s\n", recording_->warning().c_str());
  if (recording_->recording())
    std::fprintf(stderr, "robot_agent: recording into %s\n", recording_->bag_dir().c_str());
  for (const auto& w : loop_->realtime_warnings())
    std::fprintf(stderr, "robot_agent: warning: %s\n", w.c_str());
  std::fprintf(stderr, "robot_agent: %s, %.0f Hz, session %016llx\n", devices_->description(),
               cfg_.base.loop.rate_hz, static_cast<unsigned long long>(id_.session_id));

  RobotTelemetry t{};
  std::string latch_error;
  auto drain_and_save = [&] {
    telemetry_slot_.read(t);
    SafetyTransition tr;
    while (transitions_.pop(tr)) transition_log_.push_back(tr);
    const bool saved = latch_saver_->poll(t.latch, t.latch_version, &latch_error);
    latch_save_failed_.store(latch_saver_->failed() || marker_failed_, std::memory_order_relaxed);
    return saved;
  };
  agent::run_status_loop(cfg_.base.loop, options_, *loop_, id_.start_mono_ns, [&] {
    poll_local_estop();
    edge_->publish_link_stats();
    if (!drain_and_save())
      std::fprintf(stderr, "robot_agent: cannot save the e-stop latch: %s\n", latch_error.c_str());
    return status_line(t);
  });
  // Shutdown (SIGTERM, SIGINT, --duration): the e-stop's settle then cut, unlatched —
  // controlled stop, lower, damp — and only then are the motors disabled. Bounded by
  // safety.estop_max_stop_s (the supervisor damps then at the latest) plus a margin, well
  // inside systemd's TimeoutStopSec.
  drain_and_save();
  const RobotTelemetry at_stop = t;  // the run's outcome, reported as such
  const std::size_t transitions_at_stop = transition_log_.size();
  const auto state = static_cast<safety::SafetyState>(t.safety_state);
  const std::int64_t stop_ns = mono_now_ns();
  shutdown_.store(true, std::memory_order_relaxed);
  const std::int64_t give_up_ns =
      mono_now_ns() + static_cast<std::int64_t>((cfg_.safety.estop_max_stop_s + 1.0) * 1e9);
  bool settled = false;
  while (!settled && mono_now_ns() < give_up_ns) {
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
    drain_and_save();
    settled = t.safety_state == static_cast<std::uint32_t>(safety::SafetyState::kEstopped) &&
              t.motors_damped;
  }
  if (!settled)
    std::fprintf(stderr, "robot_agent: shutdown: motors not damped by the supervisor in time\n");
  const ShutdownReport report{settled, static_cast<double>(mono_now_ns() - stop_ns) * 1e-9,
                              transitions_at_stop};
  loop_->stop();
  drain_and_save();
  devices_->motors().disable();
  // A clean exit: settled (or given up) and the motors disabled. The next start is not an
  // unclean one (the latch, if any, is still restored).
  if (!run_marker_->remove(&marker_error))
    std::fprintf(stderr, "robot_agent: %s\n", marker_error.c_str());
  edge_->close();  // no listener callbacks after this: the monitor's final summaries are exact
  if (recording_->recording())
    std::fprintf(stderr, "robot_agent: %s\n", recording_->stop().c_str());
  print_summary(at_stop, t, report);
  return state == safety::SafetyState::kFaulted || state == safety::SafetyState::kFallen
             ? agent::kExitSafetyStop
             : agent::kExitOk;
}

}  // namespace satyrr::robot
