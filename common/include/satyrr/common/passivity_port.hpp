#pragma once
// One port of the two-port time-domain passivity network (TDPN) across the delayed channel
// between the HMI and the robot (force feedback, issue 19; robot_agent/safety/FORCE_FEEDBACK.md has
// the power pairs and the equations). Pure: plain numbers in and out, time given as dt.
//
// Each agent runs one port. Per step, with the port's effort e and flow v:
//   P_in  = s e v                 power into the channel at this port (s: the port's sign)
//   E_in += max(P_in, 0) dt       energy that entered the channel here
//   out   = max(-P_in, 0) dt      energy that would leave the channel here this step
// The other port's E_in arrives over the channel, delayed (PassivityPort topic); relative to
// its first sample of the remote session (a restarted peer starts from zero, never with the
// old session's budget). The observed energy of this side of the network is
//   W = E_in_remote(t - T) - E_out_local(t)          (Artigas et al., TDPN)
// and passivity needs W >= 0 at both ports. The controller dissipates only when this step's
// outflow would make W negative: the port's output (the HMI's rendered force, or the robot's
// delivered flow) is scaled by k = max(W_before, 0) / out in [0, 1], so the energy that leaves
// is exactly what is left; the rest (1 - k) out is booked as dissipated. An inflow step is
// never touched (the operator leaning against the rendered force keeps all of it).
// No allocation, lock, log or throw.
#include <cstdint>

namespace satyrr::passivity {

// HMI port: effort = force rendered on the operator (N, +x forward), flow = the velocity
// command (m/s): energy enters when the operator moves against the force, s = -1.
// Robot port: effort = the disturbance estimate (N), flow = the velocity command the robot
// uses (m/s): energy enters when the environment pushes along the motion, s = +1.
enum class PortSign : int { kHmi = -1, kRobot = 1 };

struct PortConfig {
  PortSign sign = PortSign::kHmi;
  bool control = true;       // false: observe only (W may go negative), never modify the output
  double tolerance_j = 0.0;  // W may go this far below 0 before the controller acts (>= 0)
};

struct PortStep {
  double output = 0.0;       // the port's output after the controller (scaled by k)
  double scale = 1.0;        // k
  double power_in_w = 0.0;   // P_in with the controlled output
  bool dissipating = false;  // k < 1 this step
};

struct PortEnergies {
  double energy_in_j = 0.0;   // entered the channel at this port
  double energy_out_j = 0.0;  // left the channel at this port (after the controller)
  double dissipated_j = 0.0;  // taken out by this port's controller
  double remote_energy_in_j =
      0.0;                         // the other port's E_in (relative to its session's first sample)
  double observed_energy_j = 0.0;  // W = remote E_in - E_out
};

// The other port's newest report as the local step takes it (present = false: none yet).
struct RemotePort {
  bool present = false;
  std::uint64_t session_id = 0;
  double energy_in_j = 0.0;
};

class PassivityPort {
 public:
  explicit PassivityPort(const PortConfig& config) : cfg_(config) {}

  // The other port's newest report: its session id and cumulative E_in. A new session id
  // (or the first report) sets the base, so its E_in counts from there.
  void on_remote(std::uint64_t remote_session_id, double remote_energy_in_j) noexcept;
  // One step. `output_is_effort`: the output this port controls is the effort (HMI) or the
  // flow (robot); the other quantity is the port's input. Non-finite values: the output is
  // zeroed and nothing is booked.
  PortStep step(double effort, double flow, bool output_is_effort, double dt_s) noexcept;
  // Start over (a new session of this agent): every energy zeroed, the remote base re-taken.
  void reset() noexcept;

  const PortEnergies& energies() const noexcept { return e_; }
  const PortConfig& config() const noexcept { return cfg_; }

 private:
  PortConfig cfg_;
  PortEnergies e_{};
  std::uint64_t remote_session_ = 0;
  double remote_base_j_ = 0.0;
  bool remote_seen_ = false;
};

}  // namespace satyrr::passivity
