#pragma once
// Force-feedback hook: turns a ForceFeedback sample (a wrench on the operator's torso, HMI
// frame, at the torso point) into a generalised force on q = (p_x, gamma_h), added on top
// of the virtual spring. The two-actuator device can render F_x and M_z only.
// The default renders nothing. A sample older than max_age or marked invalid is gated out
// through a ramp (ForceFeedbackGate), never dropped in one step; so is the feedback while
// the operator has it off or the robot is not driven (TELEOPERATED / DEGRADED). The rendered
// generalised force is rate limited (max_rate_n_per_s per component).
#include <Eigen/Dense>
#include <cstdint>
#include <memory>

#include "satyrr/common/config_fields.hpp"
#include "satyrr/common/passivity_port.hpp"
#include "satyrr/common/range.hpp"
#include "satyrr/hmi/torso_force_renderer.hpp"

namespace satyrr::hmi {

struct ForceFeedbackInput {
  bool present = false;  // a sample has been received at all
  bool valid = false;    // the sample's own valid flag
  std::int64_t receive_stamp_mono_ns = 0;
  double force_n[3] = {0.0, 0.0, 0.0};
  double torque_nm[3] = {0.0, 0.0, 0.0};
  std::int64_t sample_stamp_realtime_ns = 0;  // the robot's sample time (its realtime clock)
};

class ForceFeedbackRenderer {
 public:
  virtual ~ForceFeedbackRenderer() = default;
  // Generalised force (N, N m) for the current torso state. Called at 1 kHz: no allocation.
  virtual Eigen::Vector2d render(const ForceFeedbackInput& in,
                                 const Eigen::Vector2d& q) noexcept = 0;
};

class NullForceFeedbackRenderer final : public ForceFeedbackRenderer {
 public:
  Eigen::Vector2d render(const ForceFeedbackInput&, const Eigen::Vector2d&) noexcept override {
    return Eigen::Vector2d::Zero();
  }
};

// Renders gain * (F_x, M_z) of the received wrench.
class DirectWrenchRenderer final : public ForceFeedbackRenderer {
 public:
  explicit DirectWrenchRenderer(double gain) : gain_(gain) {}
  Eigen::Vector2d render(const ForceFeedbackInput& in, const Eigen::Vector2d&) noexcept override {
    return gain_ * Eigen::Vector2d(in.force_n[0], in.torque_nm[2]);
  }

 private:
  double gain_;
};

struct ForceFeedbackConfig {
  enum class Renderer { kNone, kDirect } renderer = Renderer::kNone;
  double gain = 1.0;
  double max_age_s = 0.05;
  double ramp_in_s = 0.3;
  double ramp_out_s = 0.3;
  double max_rate_n_per_s = 500.0;  // slew limit of the rendered force (and N m/s of the moment)
  bool enabled_at_start = true;     // the operator's enable before any "feedback on/off"
  // The HMI's port of the two-port passivity network (FORCE_FEEDBACK.md).
  bool passivity_control = true;  // false: observe only (test and tuning)
  double passivity_tolerance_j = 0.0;
  double port_rate_hz = 250.0;  // PassivityPort published this often

  // Throws std::invalid_argument naming the field ("force_feedback.gain") and the value.
  // Parsed from YAML by satyrr::hmi_core_config (satyrr/hmi/hmi_config_yaml.hpp).
  void validate() const;
};

// The field table of the `force_feedback:` section (satyrr/common/config_fields.hpp): each
// key once; the member initialisers are the defaults.
inline constexpr fields::Named<ForceFeedbackConfig::Renderer> kRendererNames[] = {
    {"none", ForceFeedbackConfig::Renderer::kNone},
    {"direct", ForceFeedbackConfig::Renderer::kDirect}};
inline constexpr fields::Named<bool> kPassivityModeNames[] = {{"control", true},
                                                              {"observe", false}};

template <class V, fields::Of<ForceFeedbackConfig> C>
void visit_fields(V& v, C& c) {
  v.choice("renderer", c.renderer, kRendererNames,
           "none: no force on the torso; direct: the robot's disturbance estimate x gain");
  v.number("gain", c.gain, Range::closed(0.0, 10.0), "rendered force per estimated force");
  v.scaled("max_age_ms", "max_age_s", c.max_age_s, 1e-3, Range{0.0, 1000.0, false, true},
           "older ForceFeedback samples are not rendered (ramped out)");
  v.number("ramp_in_s", c.ramp_in_s, Range::non_negative(), "fade in: never a step");
  v.number("ramp_out_s", c.ramp_out_s, Range::non_negative(), "fade out: never a step");
  v.number("max_rate_n_per_s", c.max_rate_n_per_s, Range::positive(),
           "slew limit of the rendered force (and N m/s of the moment)");
  v.boolean("enabled_at_start", c.enabled_at_start,
            "the operator's enable before any feedback on/off");
  v.group("passivity", "the HMI's port of the two-port passivity network (FORCE_FEEDBACK.md)",
          [&c](auto& g) {
            g.choice("mode", c.passivity_control, kPassivityModeNames,
                     "control: the passivity controller dissipates; observe: no dissipation "
                     "(tests, tuning)");
            g.number("tolerance_j", c.passivity_tolerance_j, Range::non_negative(),
                     "observed energy may go this far below 0 before it acts");
            g.number("port_rate_hz", c.port_rate_hz, Range::closed(10.0, 1000.0),
                     "PassivityPort published this often");
          });
}

std::unique_ptr<ForceFeedbackRenderer> make_force_feedback_renderer(const ForceFeedbackConfig& c);

// Freshness gate: ramps the feedback in while samples are present, valid and younger than
// max_age_s, the operator has it on and the robot is driven, and out
// otherwise; holds the last good wrench while ramping out; then slews the result at
// max_rate_n_per_s.
struct FeedbackConditions {
  bool operator_enable = true;  // the operator's switch
  bool driving = false;         // the robot is driven (TELEOPERATED / DEGRADED) and the link is up
  double robot_velocity_mps =
      0.0;  // RobotState: the passivity port's flow in the acceleration mapping
};

class ForceFeedbackGate {
 public:
  explicit ForceFeedbackGate(const ForceFeedbackConfig& c)
      : config_(c), ramp_(c.ramp_in_s, c.ramp_out_s) {}
  Eigen::Vector2d step(ForceFeedbackRenderer& renderer, const ForceFeedbackInput& in,
                       const Eigen::Vector2d& q, const FeedbackConditions& cond,
                       std::int64_t now_mono_ns, double dt_s) noexcept {
    const double age_s = static_cast<double>(now_mono_ns - in.receive_stamp_mono_ns) * 1e-9;
    const bool fresh =
        in.present && in.valid && age_s <= config_.max_age_s && age_s >= -config_.max_age_s;
    const bool on = fresh && cond.operator_enable && cond.driving;
    if (fresh) {
      const Eigen::Vector2d tau = renderer.render(in, q);
      if (tau.allFinite()) last_tau_ = tau;
    }
    scaled_ = fresh ? last_tau_ : Eigen::Vector2d::Zero();
    const Eigen::Vector2d target = ramp_.step(on, dt_s) * last_tau_;
    const double max_step = config_.max_rate_n_per_s * (dt_s > 0.0 ? dt_s : 0.0);
    out_ += (target - out_).cwiseMax(-max_step).cwiseMin(max_step);
    return out_;
  }
  double ramp() const noexcept { return ramp_.value(); }
  // gain x the newest fresh sample (before ramp, rate limit and passivity), zero when stale.
  const Eigen::Vector2d& scaled() const noexcept { return scaled_; }

 private:
  ForceFeedbackConfig config_;
  Ramp ramp_;
  Eigen::Vector2d last_tau_ = Eigen::Vector2d::Zero();
  Eigen::Vector2d scaled_ = Eigen::Vector2d::Zero();
  Eigen::Vector2d out_ = Eigen::Vector2d::Zero();
};

}  // namespace satyrr::hmi
