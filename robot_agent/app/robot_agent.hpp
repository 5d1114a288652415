#pragma once
// robot_agent: its DDS edge receives TeleopCommand and OperatorControl at arrival (link
// monitor -> LatestSlots); the 833 Hz loop thread runs RobotLoop (read devices -> RobotCore:
// safety, estimate, balance -> write motors -> tick) with the edge's newest inputs and
// publishes RobotState at the end of each step, after the motors' cycle and the control
// computation (on the loop thread: no publisher thread); a status thread publishes LinkStats, saves
// the e-stop latch, reads the local e-stop, prints status. A run marker beside the latch file
// exists while the loop runs (persistence/run_marker.hpp): restart is not re-enable.
#include <atomic>
#include <cstddef>
#include <memory>
#include <vector>

#include "robot_config.hpp"
#include "robot_dds_edge.hpp"
#include "robot_devices.hpp"
#include "robot_telemetry.hpp"
#include "satyrr/agent/agent_identity.hpp"
#include "satyrr/agent/loop_thread.hpp"
#include "satyrr/agent/options.hpp"
#include "satyrr/common/latest_slot.hpp"
#include "satyrr/common/passivity_port.hpp"
#include "satyrr/common/publish_pacer.hpp"
#include "satyrr/common/spsc_ring.hpp"
#include "satyrr/recorder/agent_recording.hpp"
#include "satyrr/robot/core/robot_core.hpp"
#include "satyrr/robot/loop/robot_loop.hpp"
#include "satyrr/robot/persistence/estop_latch_store.hpp"
#include "satyrr/robot/persistence/run_marker.hpp"

namespace satyrr::robot {

class RobotAgent {
 public:
  RobotAgent(RobotAgentConfig cfg, agent::AgentOptions options);
  ~RobotAgent();
  int run();

 private:
  void step(std::int64_t deadline_mono_ns);
  void update_telemetry();
  void force_feedback_step(std::int64_t now_mono_ns);
  void poll_local_estop();
  std::string status_line(const RobotTelemetry& t) const;
  struct ShutdownReport {
    bool settled = false;              // ESTOPPED and damped before the motors were disabled
    double duration_s = 0.0;           // shutdown request -> damped (or given up)
    std::size_t first_transition = 0;  // transition_log_ index of the shutdown's own
  };
  // `t`: the telemetry when the shutdown began (the run's outcome); `end`: after settle then cut.
  void print_summary(const RobotTelemetry& t, const RobotTelemetry& end,
                     const ShutdownReport& shutdown) const;

  RobotAgentConfig cfg_;
  agent::AgentOptions options_;
  agent::AgentIdentity id_;

  std::unique_ptr<persistence::FileEstopLatchStore> latch_store_;
  std::unique_ptr<persistence::EstopLatchSaver> latch_saver_;
  std::unique_ptr<persistence::RunMarker> run_marker_;
  bool marker_failed_ = false;  // status thread
  std::unique_ptr<RobotDevices> devices_;
  std::unique_ptr<RobotLoop<core::RobotCore>> robot_loop_;
  std::unique_ptr<recorder::AgentRecording>
      recording_;                       // `recording:`, fed by the edge: outlives it
  std::unique_ptr<RobotDdsEdge> edge_;  // made on the DDS set-up thread (its threads' priority)
  std::vector<std::string> dds_warnings_;

  // Status thread -> loop: local e-stop input (a file on the robot computer).
  std::atomic<bool> local_estop_{false};
  std::atomic<bool> local_reset_{false};
  // Status thread -> loop: shutting down (settle then cut before the motors are disabled).
  std::atomic<bool> shutdown_{false};
  // Status thread -> loop: the latch store's last save failed (arming refused when required).
  std::atomic<bool> latch_save_failed_{false};

  // Loop thread.
  RobotTelemetry telemetry_{};
  LatestSlot<RobotTelemetry> telemetry_slot_;
  SpscRing<SafetyTransition, 256> transitions_;
  std::uint32_t last_state_ = 0xFFFFFFFFU;
  // Force feedback (FORCE_FEEDBACK.md): ForceFeedback + PassivityPort pacing, the robot's port.
  PublishPacer ff_pacer_;
  passivity::PassivityPort robot_port_{{passivity::PortSign::kRobot, false, 0.0}};
  std::uint64_t ff_published_ = 0;
  LatestSlot<passivity::PortEnergies> port_slot_;  // loop -> status thread (summary)

  // Status thread.
  std::vector<SafetyTransition> transition_log_;

  std::unique_ptr<agent::LoopThread> loop_;
};

}  // namespace satyrr::robot
