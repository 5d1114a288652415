// Today's SafetySupervisor (verdict types and the transition table) against the frozen
// reference (reference_supervisor/, the supervisor before issue 24 item 4), in lock-step on the
// same inputs: (a) seeded random input sequences biased to reach every state and reason, (b)
// scripted scenarios like the fault suite's. Every step's whole SafetyOutput must be equal.
// Issue 27's deliberate changes (items 1 and 6) are not the supervisor's: who owns the HMI
// latch is OperatorAuthority's (the loop, in front of SafetyInput::estop) and "no IMU sample
// yet" is RobotCore's (SafetyInput::devices.imu_age_s infinite, not 0); both supervisors get
// the same inputs and still agree on every step, an infinite age included (scenario below).
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <functional>
#include <limits>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include "reference_supervisor.hpp"
#include "satyrr/robot/safety/safety_supervisor.hpp"

namespace satyrr::robot::safety {
namespace {

constexpr std::int64_t kStepNs = 1'200'000;  // 833 Hz
constexpr std::uint64_t kSessions[3] = {0xA11CE, 0xB0B, 0xC0FFEE};

WriterId writer(std::uint8_t participant, std::uint8_t entity) {
  WriterId w;
  w.guid[0] = participant;
  w.guid[15] = entity;
  return w;
}

// Field by field: every member of SafetyOutput. Empty when equal.
std::string difference(const SafetyOutput& a, const SafetyOutput& b) {
  std::ostringstream d;
  auto field = [&](const char* name, auto x, auto y) {
    if (!(x == y)) d << name << " " << +x << " != " << +y << "; ";
  };
  field("state", static_cast<int>(a.state), static_cast<int>(b.state));
  field("reason", static_cast<unsigned>(a.reason), static_cast<unsigned>(b.reason));
  field("motor_mode", static_cast<int>(a.motor_mode), static_cast<int>(b.motor_mode));
  field("commands_drive", a.commands_drive, b.commands_drive);
  field("command_status", static_cast<unsigned>(a.command_status),
        static_cast<unsigned>(b.command_status));
  field("speed_cap_mps", a.speed_cap_mps, b.speed_cap_mps);
  field("ramp_to_zero", a.ramp_to_zero, b.ramp_to_zero);
  field("ramp_decel_mps2", a.ramp_decel_mps2, b.ramp_decel_mps2);
  field("ramp_jerk_mps3", a.ramp_jerk_mps3, b.ramp_jerk_mps3);
  field("standstill", a.standstill, b.standstill);
  field("lower_body", a.lower_body, b.lower_body);
  field("controller_session_id", a.controller_session_id, b.controller_session_id);
  field("control.session_id", a.control.session_id, b.control.session_id);
  if (!(a.control.writer == b.control.writer)) d << "control.writer differs; ";
  field("latch.hmi", a.latch.hmi, b.latch.hmi);
  field("latch.local", a.latch.local, b.latch.local);
  field("latch_changed", a.latch_changed, b.latch_changed);
  field("latch_version", a.latch_version, b.latch_version);
  field("fault_flags", a.fault_flags, b.fault_flags);
  field("transitions", a.counters.transitions, b.counters.transitions);
  field("rejected_foreign_commands", a.counters.rejected_foreign_commands,
        b.counters.rejected_foreign_commands);
  field("rejected_foreign_writer", a.counters.rejected_foreign_writer,
        b.counters.rejected_foreign_writer);
  field("invalid_commands", a.counters.invalid_commands, b.counters.invalid_commands);
  field("refused_estop_resets", a.counters.refused_estop_resets, b.counters.refused_estop_resets);
  field("refused_enables", a.counters.refused_enables, b.counters.refused_enables);
  return d.str();
}

// What the loop would hand the supervisor: an operator, a link, devices and a crude plant.
struct World {
  // operator side
  bool streaming = false;
  int session = 0;        // index into kSessions
  bool intruder = false;  // commands of the session come from another writer (same id)
  bool checking_in = true;
  double checkin_period_s = 0.05;
  bool arm = false;
  TeleopMode mode = TeleopMode::kVelocity;
  double v_cmd = 0.0;
  double yaw = 0.0;
  double tilt = 0.0;
  bool poison = false;        // NaN in a value
  bool out_of_range = false;  // an absurd value
  bool enable = false;        // one step
  bool drop_present = false;  // the slot empty (nothing received yet)
  bool age_nan = false;
  // link
  bool loss_valid = true;
  double loss = 0.0;
  bool latency_valid = true;
  double p99 = 5.0;
  // e-stop
  bool hmi_estop = false, hmi_reset = false, local_estop = false, local_reset = false,
       shutdown = false;
  bool end_session = false;  // one step
  // devices
  std::uint32_t silent = 0;
  double imu_age = 0.002;
  bool bus_off = false, torque = false, speed = false;
  // controller
  bool ready = true, fallen = false, height_settled_random = false;
  bool no_compat = false, save_failed = false;
  std::int64_t gap_ns = kStepNs;  // this step's period
};

class Rig {
 public:
  Rig(const SafetyConfig& cfg, const SupervisorStart& start)
      : now_(start_ns_), fresh_(cfg, start), ref_(cfg, start) {}

  // One step of both; false on the first difference (message in `why`).
  bool step(const World& w, std::string& why) {
    now_ += w.gap_ns;
    in_.now_mono_ns = now_;
    CommandInput& c = in_.command;
    const std::uint64_t session = kSessions[w.session];
    if (w.streaming) {
      c.present = true;
      c.age_s = 0.0005;
      if (c.session_id != session) c.seq = 0;
      c.session_id = session;
      ++c.seq;
      c.writer = w.intruder ? writer(9, 3) : writer(static_cast<std::uint8_t>(1 + w.session), 3);
      c.setpoint.mode = w.mode;
      c.setpoint.forward_velocity_mps = w.poison         ? std::numeric_limits<double>::quiet_NaN()
                                        : w.out_of_range ? 9.0
                                                         : w.v_cmd;
      c.setpoint.yaw_rate_radps = w.yaw;
      c.setpoint.tilt_des_rad = w.tilt;
      c.setpoint.arm_request = w.arm;
      if (w.checking_in &&
          (in_.op.checkin_session_id != session ||
           static_cast<double>(now_ - last_checkin_ns_) * 1e-9 >= w.checkin_period_s)) {
        in_.op.checkin_present = true;
        in_.op.checkin_session_id = session;
        in_.op.checkin_rx_mono_ns = now_;
        last_checkin_ns_ = now_;
      }
    } else if (c.present) {
      c.age_s += static_cast<double>(w.gap_ns) * 1e-9;
    }
    if (w.drop_present) c = CommandInput{};
    if (w.age_nan && c.present) c.age_s = std::numeric_limits<double>::quiet_NaN();
    in_.link = {w.loss_valid, w.loss, w.latency_valid, w.p99};
    in_.estop.hmi_estop = w.hmi_estop;
    in_.estop.hmi_reset = w.hmi_reset;
    in_.estop.local_estop = w.local_estop;
    in_.estop.local_reset = w.local_reset;
    in_.estop.shutdown = in_.estop.shutdown || w.shutdown;
    in_.estop.ended_session_id = w.end_session ? session : 0;
    in_.devices = {w.silent, w.imu_age, w.bus_off, w.torque, w.speed};
    // The plant: the body follows a driving command, else the stop ramp brings it to rest.
    const bool driving = last_.commands_drive;
    const double target = driving ? std::fmin(w.v_cmd, last_.speed_cap_mps) : 0.0;
    const double accel = driving ? 2.0 : (last_.state == SafetyState::kEstopped ? 2.0 : 1.0);
    const double dt = static_cast<double>(w.gap_ns) * 1e-9;
    const double dv = std::clamp(target - ref_speed_, -accel * dt, accel * dt);
    ref_speed_ = std::isfinite(target) ? ref_speed_ + dv : ref_speed_;
    ref_accel_ = dv / dt;
    speed_ = last_.motor_mode == MotorMode::kBalancing ? ref_speed_ : speed_ * 0.99;
    lowering_steps_ = last_.lower_body ? lowering_steps_ + 1 : 0;
    in_.controller.ready = w.ready;
    in_.controller.fallen = w.fallen;
    in_.controller.measured_forward_speed_mps = speed_;
    in_.controller.reference_forward_speed_mps = ref_speed_;
    in_.controller.reference_forward_accel_mps2 = ref_accel_;
    in_.controller.height_settled = lowering_steps_ > 200 || w.height_settled_random;
    in_.peers.no_compatible_hmi = w.no_compat;
    in_.op.enable = w.enable;
    in_.store.latch_save_failed = w.save_failed;

    SafetyOutput a{};
    SafetyOutput b{};
    fresh_.step(in_, a);
    ref_.step(in_, b);
    ++steps_;
    last_ = a;
    why = difference(a, b);
    return why.empty();
  }
  const SafetyOutput& out() const { return last_; }
  std::uint64_t steps() const { return steps_; }

 private:
  static constexpr std::int64_t start_ns_ = 1'000'000'000;
  std::int64_t now_;
  SafetySupervisor fresh_;
  safety_reference::SafetySupervisor ref_;
  SafetyInput in_{};
  SafetyOutput last_{};
  std::int64_t last_checkin_ns_ = 0;
  double speed_ = 0.0, ref_speed_ = 0.0, ref_accel_ = 0.0;
  int lowering_steps_ = 0;
  std::uint64_t steps_ = 0;
};

// Coverage of what the runs reached (the new supervisor's outputs; the reference's are equal).
struct Coverage {
  std::array<std::uint64_t, 8> states{};
  std::array<std::uint64_t, 64> reasons{};
  std::array<std::uint64_t, 64> statuses{};
  void add(const SafetyOutput& o) {
    ++states[static_cast<std::size_t>(o.state)];
    ++reasons[static_cast<std::size_t>(o.reason) & 63u];
    ++statuses[static_cast<std::size_t>(o.command_status) & 63u];
  }
};

SafetyConfig quick_config(std::mt19937_64& rng) {
  SafetyConfig cfg;
  // Short holds so that long sequences pass through every state many times.
  cfg.degrade_latency_hold_s = 0.3;
  cfg.recover_hold_s = 0.2;
  cfg.fault_clear_hold_s = 0.2;
  cfg.upright_hold_s = 0.2;
  cfg.session_timeout_s = 0.4;
  cfg.operator_checkin_timeout_s = 0.2;
  cfg.torque_limit_hold_s = 0.1;
  cfg.speed_limit_hold_s = 0.1;
  cfg.estop_max_stop_s = 1.0;
  cfg.arm.hold_s = 0.1;
  cfg.balance_start = rng() % 2 ? BalanceStart::kAutomatic : BalanceStart::kOperatorEnable;
  cfg.arm.trigger = rng() % 3 == 0 ? ArmTrigger::kHold : ArmTrigger::kRisingEdge;
  cfg.latch_store_required = rng() % 2 == 0;
  return cfg;
}

SupervisorStart random_start(std::mt19937_64& rng) {
  switch (rng() % 6) {
    case 0:
      return supervisor_start(EstopLatch{true, false}, false);
    case 1:
      return supervisor_start(EstopLatch{}, true);
    case 2:
      return supervisor_start(StoredLatchStatus::kMissing, EstopLatch{}, true, false);
    case 3:
      return supervisor_start(StoredLatchStatus::kOk, EstopLatch{}, true, true);
    default:
      return SupervisorStart{};
  }
}

// Biased random walk of the world: rare events, regimes that last, the operator's habits.
class RandomWorld {
 public:
  explicit RandomWorld(std::uint64_t seed) : rng_(seed) {}
  std::mt19937_64& rng() { return rng_; }

  void next(World& w) {
    auto p = [&](double prob) {
      return std::uniform_real_distribution<double>(0.0, 1.0)(rng_) < prob;
    };
    // one-step pulses end
    w.enable = false;
    w.end_session = false;
    w.drop_present = false;
    w.age_nan = false;
    w.gap_ns = kStepNs;
    if (p(0.0005))
      w.gap_ns = static_cast<std::int64_t>(1.5e9);  // a stalled loop
    else if (p(0.01))
      w.gap_ns = kStepNs * static_cast<std::int64_t>(1 + rng_() % 50);
    // operator
    if (p(w.streaming ? 0.0015 : 0.01)) w.streaming = !w.streaming;
    if (p(0.0005)) w.session = static_cast<int>(rng_() % 3);
    if (p(0.0005)) w.intruder = !w.intruder && p(0.5);
    if (w.intruder && p(0.01)) w.intruder = false;
    if (p(w.checking_in ? 0.0005 : 0.005)) w.checking_in = !w.checking_in;
    if (p(0.02)) w.arm = !w.arm;
    if (p(0.001)) w.mode = static_cast<TeleopMode>(rng_() % 3);
    if (p(0.01)) w.v_cmd = p(0.6) ? 0.0 : std::uniform_real_distribution<double>(-1.5, 1.5)(rng_);
    if (p(0.005)) w.yaw = p(0.7) ? 0.0 : std::uniform_real_distribution<double>(-1.0, 1.0)(rng_);
    if (p(0.005)) w.tilt = p(0.7) ? 0.0 : std::uniform_real_distribution<double>(-0.1, 0.1)(rng_);
    w.poison = w.poison ? p(0.9) : p(0.0003);
    w.out_of_range = w.out_of_range ? p(0.9) : p(0.0003);
    w.enable = p(0.003);
    w.end_session = p(0.0003);
    w.drop_present = p(0.0002);
    w.age_nan = p(0.0002);
    // link regimes
    if (p(0.002)) w.loss = std::array<double, 5>{0.0, 5.0, 15.0, 25.0, 60.0}[rng_() % 5];
    if (p(0.0005)) w.loss_valid = !w.loss_valid;
    if (p(0.002))
      w.p99 = std::array<double, 6>{
          2.0, 10.0, 30.0, 45.0, 80.0, std::numeric_limits<double>::quiet_NaN()}[rng_() % 6];
    if (p(0.0005)) w.latency_valid = !w.latency_valid;
    // e-stop
    w.hmi_estop = w.hmi_estop ? p(0.995) : p(0.0004);
    w.local_estop = w.local_estop ? p(0.995) : p(0.0002);
    if (p(0.01)) w.hmi_reset = !w.hmi_reset;
    if (p(0.01)) w.local_reset = !w.local_reset;
    if (p(0.000005)) w.shutdown = true;
    // devices
    w.silent = w.silent ? (p(0.995) ? w.silent : 0u) : (p(0.0002) ? 1u << (rng_() % 4) : 0u);
    w.bus_off = w.bus_off ? p(0.995) : p(0.0001);
    w.torque = w.torque ? p(0.995) : p(0.0002);
    w.speed = w.speed ? p(0.995) : p(0.0002);
    if (p(0.001))
      w.imu_age = std::array<double, 4>{0.002, 0.002, 0.2,
                                        std::numeric_limits<double>::quiet_NaN()}[rng_() % 4];
    // controller and the rest
    w.ready = w.ready ? p(0.9995) : p(0.01);
    w.fallen = w.fallen ? p(0.998) : p(0.0002);
    w.height_settled_random = p(0.001);
    w.no_compat = w.no_compat ? p(0.998) : p(0.0002);
    w.save_failed = w.save_failed ? p(0.998) : p(0.0002);
  }

 private:
  std::mt19937_64 rng_;
};

TEST(SupervisorLockstep,
     when_seeded_random_inputs_drive_both_expect_every_output_equal_to_the_reference) {
  constexpr int kSeeds = 200;
  constexpr int kStepsPerSeed = 20000;
  Coverage cov;
  std::uint64_t steps = 0;
  std::uint64_t differences = 0;
  for (int seed = 1; seed <= kSeeds; ++seed) {
    RandomWorld rw(static_cast<std::uint64_t>(seed) * 0x9E3779B97F4A7C15ull);
    const SafetyConfig cfg = quick_config(rw.rng());
    Rig rig(cfg, random_start(rw.rng()));
    World w;
    for (int i = 0; i < kStepsPerSeed; ++i) {
      rw.next(w);
      std::string why;
      if (!rig.step(w, why)) {
        if (++differences <= 5) ADD_FAILURE() << "seed " << seed << " step " << i << ": " << why;
        break;  // the two have diverged: the rest of this sequence compares nothing
      }
      cov.add(rig.out());
    }
    steps += rig.steps();
  }
  EXPECT_EQ(differences, 0u);
  for (std::size_t s = 0; s < cov.states.size(); ++s)
    EXPECT_GT(cov.states[s], 0u) << "state never reached: "
                                 << to_string(static_cast<SafetyState>(s));
  int reasons = 0;
  for (std::uint64_t n : cov.reasons) reasons += n > 0;
  int statuses = 0;
  for (std::uint64_t n : cov.statuses) statuses += n > 0;
  std::printf(
      "lock-step random: %d seeds, %llu steps compared, %llu differences; %d transition reasons "
      "and %d "
      "command statuses reached\n",
      kSeeds, static_cast<unsigned long long>(steps), static_cast<unsigned long long>(differences),
      reasons, statuses);
  for (std::size_t s = 0; s < cov.states.size(); ++s)
    std::printf("  %-12s %llu steps\n", to_string(static_cast<SafetyState>(s)),
                static_cast<unsigned long long>(cov.states[s]));
  std::printf("  reasons never reached:");
  for (std::uint32_t r = 0; r <= static_cast<std::uint32_t>(SafetyReason::kNotEnabled); ++r)
    if (cov.reasons[r] == 0) std::printf(" '%s'", to_string(static_cast<SafetyReason>(r)));
  std::printf("\n  command statuses never reached:");
  for (std::uint32_t r = 0; r <= static_cast<std::uint32_t>(SafetyReason::kNotEnabled); ++r)
    if (cov.statuses[r] == 0) std::printf(" '%s'", to_string(static_cast<SafetyReason>(r)));
  std::printf("\n");
}

// --- scripted scenarios (the fault suite's kinds of trouble, at the supervisor) -------------

struct Phase {
  double duration_s;
  std::function<void(World&)> set;
};

struct Scenario {
  const char* name;
  std::vector<Phase> phases;
};

// Enable (operator_enable), stream at rest, arm by a press, drive at 0.8 m/s.
std::vector<Phase> drive_off() {
  return {{0.3,
           [](World& w) {
             w.streaming = true;
             w.v_cmd = 0.0;
             w.arm = false;
           }},
          {0.002, [](World& w) { w.enable = true; }},
          {0.3, [](World& w) { w.enable = false; }},
          {0.1, [](World& w) { w.arm = true; }},
          {0.1, [](World& w) { w.arm = false; }},
          {2.0, [](World& w) { w.v_cmd = 0.8; }}};
}

std::vector<Scenario> scenarios() {
  auto with = [](std::vector<Phase> tail) {
    std::vector<Phase> p = drive_off();
    p.insert(p.end(), tail.begin(), tail.end());
    p.push_back({3.0, [](World&) {}});
    return p;
  };
  const auto rearm = std::vector<Phase>{{0.5,
                                         [](World& w) {
                                           w.v_cmd = 0.0;
                                           w.streaming = true;
                                         }},
                                        {0.1, [](World& w) { w.arm = true; }},
                                        {0.1, [](World& w) { w.arm = false; }},
                                        {1.0, [](World& w) { w.v_cmd = 0.5; }}};
  auto then = [](std::vector<Phase> a, const std::vector<Phase>& b) {
    a.insert(a.end(), b.begin(), b.end());
    return a;
  };
  return {
      {"baseline", with({})},
      {"loss 30 % for 4 s",
       with({{4.0, [](World& w) { w.loss = 30.0; }}, {4.0, [](World& w) { w.loss = 0.0; }}})},
      {"loss 15 % (between the thresholds)", with({{4.0, [](World& w) { w.loss = 15.0; }}})},
      {"latency 60 ms for 5 s",
       with({{5.0, [](World& w) { w.p99 = 60.0; }}, {4.0, [](World& w) { w.p99 = 5.0; }}})},
      {"one stall of 0.1 s",
       with({{0.1, [](World& w) { w.p99 = 150.0; }}, {3.0, [](World& w) { w.p99 = 5.0; }}})},
      {"partition 0.5 s, then re-arm", with(then({{0.5,
                                                   [](World& w) {
                                                     w.streaming = false;
                                                     w.checking_in = false;
                                                   }},
                                                  {0.1, [](World& w) { w.checking_in = true; }}},
                                                 rearm))},
      {"partition 2 s (session timeout)", with({{2.0,
                                                 [](World& w) {
                                                   w.streaming = false;
                                                   w.checking_in = false;
                                                 }},
                                                {1.0,
                                                 [](World& w) {
                                                   w.streaming = true;
                                                   w.checking_in = true;
                                                 }}})},
      {"check-in lost, commands flowing", with(then({{1.0, [](World& w) { w.checking_in = false; }},
                                                     {0.1, [](World& w) { w.checking_in = true; }}},
                                                    rearm))},
      {"session ended", with({{0.002, [](World& w) { w.end_session = true; }},
                              {1.0, [](World& w) { w.end_session = false; }}})},
      {"second HMI takes over after silence",
       with(then({{1.5, [](World& w) { w.session = 1; }}}, rearm))},
      {"forged writer of the controlling session",
       with({{1.0, [](World& w) { w.intruder = true; }},
             {1.0, [](World& w) { w.intruder = false; }}})},
      {"NaN command", with(then({{0.05, [](World& w) { w.poison = true; }},
                                 {0.1, [](World& w) { w.poison = false; }}},
                                rearm))},
      {"absurd command", with({{0.05, [](World& w) { w.out_of_range = true; }},
                               {0.5, [](World& w) { w.out_of_range = false; }}})},
      {"HMI e-stop while driving, reset", with(then({{2.0, [](World& w) { w.hmi_estop = true; }},
                                                     {0.5, [](World& w) { w.hmi_estop = false; }},
                                                     {0.1, [](World& w) { w.hmi_reset = true; }},
                                                     {0.5, [](World& w) { w.hmi_reset = false; }}},
                                                    rearm))},
      {"reset while the cause persists", with({{0.5, [](World& w) { w.local_estop = true; }},
                                               {0.1, [](World& w) { w.local_reset = true; }},
                                               {0.5,
                                                [](World& w) {
                                                  w.local_reset = false;
                                                  w.local_estop = false;
                                                }},
                                               {0.1, [](World& w) { w.local_reset = true; }},
                                               {0.5, [](World& w) { w.local_reset = false; }}})},
      {"local e-stop: settle then cut, lowered", with({{6.0,
                                                        [](World& w) {
                                                          w.local_estop = true;
                                                          w.v_cmd = 0.0;
                                                        }}})},
      {"e-stop, then a fall in its stop", with({{0.2, [](World& w) { w.hmi_estop = true; }},
                                                {0.5, [](World& w) { w.fallen = true; }},
                                                {1.0, [](World& w) { w.fallen = false; }}})},
      {"shutdown while driving",
       with({{0.002, [](World& w) { w.shutdown = true; }}, {6.0, [](World&) {}}})},
      {"motor silent", with({{0.5, [](World& w) { w.silent = 1u << 2; }},
                             {2.0, [](World& w) { w.silent = 0; }},
                             {0.002, [](World& w) { w.enable = true; }},
                             {0.5, [](World& w) { w.enable = false; }}})},
      {"CAN bus-off", with({{0.5, [](World& w) { w.bus_off = true; }},
                            {2.0, [](World& w) { w.bus_off = false; }}})},
      {"IMU stale", with({{0.3, [](World& w) { w.imu_age = 0.3; }},
                          {2.0, [](World& w) { w.imu_age = 0.002; }}})},
      {"torque saturation held",
       with({{1.0, [](World& w) { w.torque = true; }}, {2.0, [](World& w) { w.torque = false; }}})},
      {"speed saturation held",
       with({{1.0, [](World& w) { w.speed = true; }}, {2.0, [](World& w) { w.speed = false; }}})},
      {"fall and upright", with({{0.5, [](World& w) { w.fallen = true; }},
                                 {2.0, [](World& w) { w.fallen = false; }},
                                 {0.002, [](World& w) { w.enable = true; }},
                                 {0.5, [](World& w) { w.enable = false; }}})},
      {"controller lost",
       with({{0.2, [](World& w) { w.ready = false; }}, {2.0, [](World& w) { w.ready = true; }}})},
      {"latch save failed, arm refused",
       then(drive_off(), {{0.5,
                           [](World& w) {
                             w.v_cmd = 0.0;
                             w.save_failed = true;
                           }},
                          {0.002, [](World& w) { w.shutdown = false; }}})},
      {"incompatible HMI announced", with({{1.0, [](World& w) { w.no_compat = true; }},
                                           {1.0, [](World& w) { w.no_compat = false; }}})},
      {"no IMU sample yet at start (age infinite), then samples",
       then({{0.4, [](World& w) { w.imu_age = std::numeric_limits<double>::infinity(); }},
             {0.002, [](World& w) { w.imu_age = 0.002; }}},
            with({}))},
      {"loop stalled 1.5 s",
       with({{0.0015, [](World& w) { w.gap_ns = static_cast<std::int64_t>(1.5e9); }},
             {1.0, [](World& w) { w.gap_ns = kStepNs; }}})},
  };
}

TEST(SupervisorLockstep,
     when_scripted_fault_scenarios_run_expect_every_output_equal_to_the_reference) {
  std::uint64_t steps = 0;
  std::uint64_t differences = 0;
  Coverage cov;
  const std::vector<Scenario> all = scenarios();
  for (const Scenario& sc : all) {
    for (const BalanceStart start : {BalanceStart::kOperatorEnable, BalanceStart::kAutomatic}) {
      for (const ArmTrigger trigger : {ArmTrigger::kRisingEdge, ArmTrigger::kHold}) {
        SafetyConfig cfg;  // the defaults, as deployed
        cfg.balance_start = start;
        cfg.arm.trigger = trigger;
        Rig rig(cfg, SupervisorStart{});
        World w;
        bool diverged = false;
        for (const Phase& ph : sc.phases) {
          ph.set(w);
          const auto n =
              static_cast<int>(ph.duration_s / (static_cast<double>(kStepNs) * 1e-9) + 0.5);
          for (int i = 0; i < std::max(n, 1) && !diverged; ++i) {
            std::string why;
            if (!rig.step(w, why)) {
              diverged = true;
              if (++differences <= 5)
                ADD_FAILURE() << sc.name << ": step " << rig.steps() << ": " << why;
            }
            cov.add(rig.out());
            if (i == 0) {  // one-step pulses
              w.enable = false;
              w.end_session = false;
              if (w.gap_ns != kStepNs && ph.duration_s < 0.01) w.gap_ns = kStepNs;
            }
          }
        }
        steps += rig.steps();
      }
    }
  }
  EXPECT_EQ(differences, 0u);
  int reasons = 0;
  for (std::uint64_t n : cov.reasons) reasons += n > 0;
  std::printf(
      "lock-step scripted: %zu scenarios x 4 configs, %llu steps compared, %llu differences; %d "
      "transition "
      "reasons reached\n",
      all.size(), static_cast<unsigned long long>(steps),
      static_cast<unsigned long long>(differences), reasons);
}

}  // namespace
}  // namespace satyrr::robot::safety
