// Issue 14 (robot side, pure): the e-stop check-in, balancing only on the operator's enable,
// a latch store that fails safe, and restart is not re-enable (the supervisor's start).
#include <filesystem>
#include <fstream>
#include <string>

#include "safety_fixture.hpp"
#include "satyrr/robot/persistence/estop_latch_store.hpp"
#include "satyrr/robot/persistence/run_marker.hpp"
#include "satyrr/robot/safety/safety_config_yaml.hpp"

namespace satyrr::robot::safety::test {
namespace {

using persistence::EstopLatchSaver;
using persistence::EstopLatchStore;
using persistence::FileEstopLatchStore;
using persistence::LatchLoadResult;
using persistence::LatchLoadStatus;
using persistence::RunMarker;
using persistence::supervisor_start;
using safety::supervisor_start;

constexpr double kStepS = static_cast<double>(kStepNs) * 1e-9;

// --- e-stop check-in -------------------------------------------------------------------

TEST_F(
    SupervisorTest,
    when_the_controlling_session_stops_checking_in_expect_safe_stop_within_the_timeout_then_a_fresh_arm) {
  to_teleoperated();
  const std::int64_t last_checkin = in.op.checkin_rx_mono_ns;
  checking_in = false;  // commands keep flowing: only the OperatorControl heartbeat stops
  run_until([&] { return out.state != SafetyState::kTeleoperated; }, 2.0);
  ASSERT_EQ(out.state, SafetyState::kSafeStop);
  EXPECT_EQ(out.reason, SafetyReason::kOperatorCheckinLost);
  const double after_s = static_cast<double>(in.now_mono_ns - last_checkin) * 1e-9;
  EXPECT_GT(after_s, cfg.operator_checkin_timeout_s);
  EXPECT_LE(after_s, cfg.operator_checkin_timeout_s + kStepS + 1e-9)
      << "later than the timeout plus one step";
  EXPECT_TRUE(out.ramp_to_zero);
  EXPECT_EQ(out.motor_mode, MotorMode::kBalancing) << "a controlled stop, still balancing";

  // Check-ins back: still stopped until the operator arms again.
  checking_in = true;
  run_for(1.0);
  EXPECT_EQ(out.state, SafetyState::kSafeStop);
  arm_edge();
  EXPECT_EQ(out.state, SafetyState::kTeleoperated);
}

TEST_F(SupervisorTest,
       when_the_arming_session_has_not_checked_in_expect_arming_refused_with_checkin_status) {
  tick();
  ASSERT_EQ(out.state, SafetyState::kBalancing);
  checking_in = false;
  start_stream(kSessionA);
  run_for(0.2);
  arm_edge();
  run_for(0.1);
  EXPECT_EQ(out.state, SafetyState::kBalancing);
  EXPECT_EQ(out.command_status, SafetyReason::kOperatorCheckinLost);
  checking_in = true;
  run_for(0.1);
  EXPECT_EQ(out.command_status, SafetyReason::kNotArmed);
  arm_edge();
  EXPECT_EQ(out.state, SafetyState::kTeleoperated);
}

TEST_F(SupervisorTest, when_only_another_session_checks_in_expect_the_controller_not_refreshed) {
  to_teleoperated(kSessionA);
  checking_in = false;
  double t = 0.0;
  while (out.state == SafetyState::kTeleoperated && t < 2.0) {
    in.op.checkin_present = true;  // a second HMI's OperatorControl, fresh every step
    in.op.checkin_session_id = kSessionB;
    in.op.checkin_rx_mono_ns = in.now_mono_ns;
    tick();
    t += kStepS;
  }
  EXPECT_EQ(out.state, SafetyState::kSafeStop);
  EXPECT_EQ(out.reason, SafetyReason::kOperatorCheckinLost);
  EXPECT_NEAR(t, cfg.operator_checkin_timeout_s, 0.06);
}

TEST_F(SupervisorTest, when_checkins_come_at_the_slowest_allowed_10_hz_expect_teleoperation_holds) {
  checkin_period_ns = 100'000'000;
  to_teleoperated();
  run_for(5.0);
  EXPECT_EQ(out.state, SafetyState::kTeleoperated) << to_string(out.reason);
}

TEST(SafetyCheckinConfig,
     when_checkin_timeout_given_expect_it_used_and_out_of_range_refused_naming_the_key) {
  auto parse = [](const std::string& yaml) {
    auto root = config::ConfigSection::load_string(yaml, "robot.yaml");
    return parse_safety_config(root.section("safety"));
  };
  EXPECT_DOUBLE_EQ(parse("safety:\n  operator_checkin_timeout_s: 1.5\n").operator_checkin_timeout_s,
                   1.5);
  EXPECT_DOUBLE_EQ(parse("loop: {}\n").operator_checkin_timeout_s, 0.5);
  for (const char* bad : {"0.1", "6", "-1"}) {
    try {
      parse(std::string("safety:\n  operator_checkin_timeout_s: ") + bad + "\n");
      ADD_FAILURE() << bad << " accepted";
    } catch (const config::ConfigError& e) {
      EXPECT_EQ(e.key(), "safety.operator_checkin_timeout_s");
      EXPECT_EQ(e.line(), 2);
      EXPECT_NE(std::string(e.what()).find("robot.yaml"), std::string::npos);
    }
  }
  SafetyConfig c;
  c.operator_checkin_timeout_s = 0.05;
  EXPECT_THROW(c.validate(), std::invalid_argument);
}

// --- balancing only on the operator's enable --------------------------------------------

TEST_F(SupervisorTest,
       when_balance_start_is_operator_enable_expect_idle_until_the_enable_then_balancing) {
  cfg.balance_start = BalanceStart::kOperatorEnable;
  make();
  start_stream(kSessionA);
  run_for(2.0);
  EXPECT_EQ(out.state, SafetyState::kIdle) << "balancing started by itself";
  EXPECT_EQ(out.motor_mode, MotorMode::kDamped);
  EXPECT_EQ(out.command_status, SafetyReason::kNotEnabled);
  arm_edge();
  EXPECT_EQ(out.state, SafetyState::kIdle) << "an arm is not an enable";
  in.op.enable = true;
  tick();
  in.op.enable = false;
  EXPECT_EQ(out.state, SafetyState::kBalancing);
  EXPECT_EQ(out.reason, SafetyReason::kOperatorEnable);
  EXPECT_EQ(out.counters.refused_enables, 0U);
}

TEST_F(
    SupervisorTest,
    when_enable_comes_while_the_controller_is_not_ready_expect_refused_counted_and_not_remembered) {
  cfg.balance_start = BalanceStart::kOperatorEnable;
  make();
  in.controller.ready = false;
  run_for(0.1);
  in.op.enable = true;
  tick();
  in.op.enable = false;
  EXPECT_EQ(out.counters.refused_enables, 1U);
  in.controller.ready = true;
  run_for(2.0);
  EXPECT_EQ(out.state, SafetyState::kIdle) << "an enable refused earlier started balancing later";
}

TEST_F(SupervisorTest, when_an_estop_reset_leaves_the_motors_damped_expect_a_new_enable_needed) {
  cfg.balance_start = BalanceStart::kOperatorEnable;
  make(EstopLatch{false, true});  // restored latched: damped from the start
  ASSERT_EQ(sup->state(), SafetyState::kEstopped);
  run_for(0.2);
  in.estop.local_reset = true;
  tick();
  in.estop.local_reset = false;
  EXPECT_EQ(out.state, SafetyState::kIdle);
  run_for(1.0);
  EXPECT_EQ(out.state, SafetyState::kIdle);
  in.op.enable = true;
  tick();
  in.op.enable = false;
  EXPECT_EQ(out.state, SafetyState::kBalancing);
}

TEST(SafetyBalanceStartConfig,
     when_balance_start_absent_expect_operator_enable_and_automatic_only_when_said) {
  auto parse = [](const std::string& yaml) {
    auto root = config::ConfigSection::load_string(yaml, "robot.yaml");
    return parse_safety_config(root.section("safety"));
  };
  EXPECT_EQ(parse("loop: {}\n").balance_start, BalanceStart::kOperatorEnable);
  EXPECT_EQ(parse("safety:\n  balance_start: automatic\n").balance_start, BalanceStart::kAutomatic);
  EXPECT_THROW(parse("safety:\n  balance_start: sometimes\n"), config::ConfigError);
  EXPECT_TRUE(parse("loop: {}\n").latch_store_required);
  EXPECT_FALSE(parse("safety:\n  latch_store_required: false\n").latch_store_required);
}

// --- a latch that cannot be saved refuses arming ------------------------------------------

TEST_F(SupervisorTest,
       when_the_latch_save_failed_expect_arming_refused_with_its_reason_and_balancing_kept) {
  tick();
  ASSERT_EQ(out.state, SafetyState::kBalancing);
  in.store.latch_save_failed = true;
  start_stream(kSessionA);
  run_for(0.2);
  arm_edge();
  run_for(0.5);
  EXPECT_EQ(out.state, SafetyState::kBalancing) << "armed although the latch cannot be saved";
  EXPECT_EQ(out.motor_mode, MotorMode::kBalancing) << "a full disk must not drop a balancing robot";
  EXPECT_EQ(out.command_status, SafetyReason::kLatchSaveFailed);
  in.store.latch_save_failed = false;
  run_for(0.1);
  arm_edge();
  EXPECT_EQ(out.state, SafetyState::kTeleoperated);
}

TEST_F(SupervisorTest, when_the_latch_save_fails_while_driving_expect_driving_continues) {
  to_teleoperated();
  in.store.latch_save_failed = true;
  run_for(1.0);
  EXPECT_EQ(out.state, SafetyState::kTeleoperated);
  EXPECT_TRUE(out.commands_drive);
}

TEST_F(SupervisorTest,
       when_the_latch_store_is_not_required_expect_a_failed_save_not_to_refuse_arming) {
  cfg.latch_store_required = false;
  make();
  tick();
  in.store.latch_save_failed = true;
  start_stream(kSessionA);
  run_for(0.2);
  arm_edge();
  EXPECT_EQ(out.state, SafetyState::kTeleoperated);
}

// --- the start: latch store policy and the run marker ---------------------------------------

LatchLoadResult loaded(LatchLoadStatus status, EstopLatch latch = {}) {
  LatchLoadResult r;
  r.status = status;
  r.latch = latch;
  return r;
}

TEST(SupervisorStartRule, when_the_latch_file_is_missing_and_required_expect_local_latch_written) {
  const SupervisorStart s = supervisor_start(loaded(LatchLoadStatus::kMissing), true, false);
  EXPECT_EQ(s.latch, (EstopLatch{false, true}));
  EXPECT_EQ(s.reason, SafetyReason::kLatchStoreMissing);
  EXPECT_TRUE(s.rewrite_store);
  const SupervisorStart sim = supervisor_start(loaded(LatchLoadStatus::kMissing), false, false);
  EXPECT_FALSE(sim.latch.latched())
      << "simulation profile (latch_store_required: false): first start unlatched";
}

TEST(SupervisorStartRule, when_the_latch_file_is_corrupt_expect_both_latched_whatever_the_policy) {
  for (const bool required : {true, false}) {
    const SupervisorStart s =
        supervisor_start(loaded(LatchLoadStatus::kCorrupt, EstopLatch{true, true}), required, true);
    EXPECT_EQ(s.latch, (EstopLatch{true, true}));
    EXPECT_EQ(s.reason, SafetyReason::kLatchStoreCorrupt);
    EXPECT_TRUE(s.rewrite_store);
  }
}

TEST(SupervisorStartRule,
     when_the_last_run_exited_uncleanly_expect_a_local_latch_added_to_what_was_stored) {
  const SupervisorStart s =
      supervisor_start(loaded(LatchLoadStatus::kOk, EstopLatch{true, false}), true, true);
  EXPECT_EQ(s.latch, (EstopLatch{true, true}));
  EXPECT_EQ(s.reason, SafetyReason::kUncleanExit);
  EXPECT_TRUE(s.rewrite_store);
  const SupervisorStart clean =
      supervisor_start(loaded(LatchLoadStatus::kOk, EstopLatch{true, false}), true, false);
  EXPECT_EQ(clean.latch, (EstopLatch{true, false}));
  EXPECT_EQ(clean.reason, SafetyReason::kEstopRestored);
  EXPECT_FALSE(clean.rewrite_store);
  EXPECT_FALSE(supervisor_start(loaded(LatchLoadStatus::kOk), true, false).latch.latched());
}

TEST_F(SupervisorTest,
       when_started_after_an_unclean_exit_expect_estopped_damped_until_the_local_reset) {
  sup = std::make_unique<SafetySupervisor>(
      cfg, supervisor_start(loaded(LatchLoadStatus::kOk), true, true));
  tick();
  EXPECT_EQ(out.state, SafetyState::kEstopped);
  EXPECT_EQ(out.reason, SafetyReason::kUncleanExit);
  EXPECT_EQ(out.motor_mode, MotorMode::kDamped);
  EXPECT_TRUE(out.latch_changed) << "the local latch must be saved";
  start_stream(kSessionA);
  in.estop.hmi_reset = true;  // the HMI cannot clear the robot's local latch
  run_for(0.5);
  in.estop.hmi_reset = false;
  arm_edge();
  EXPECT_EQ(out.state, SafetyState::kEstopped);
  in.estop.local_reset = true;
  tick();
  in.estop.local_reset = false;
  EXPECT_EQ(out.state, SafetyState::kIdle);
  EXPECT_EQ(out.reason, SafetyReason::kEstopReset);
}

// --- the saver retries a failed save; the marker ---------------------------------------

class FlakyStore final : public EstopLatchStore {
 public:
  LatchLoadResult load() override { return {}; }
  bool save(const EstopLatch& latch, std::string* error) override {
    ++saves;
    if (fail) {
      if (error) *error = "disk full";
      return false;
    }
    saved = latch;
    return true;
  }
  bool fail = true;
  int saves = 0;
  EstopLatch saved{};
};

TEST(EstopLatchSaverRetry,
     when_the_probe_fails_expect_failed_until_a_poll_saves_even_without_a_latch_change) {
  FlakyStore store;
  EstopLatchSaver saver(store);
  std::string err;
  EXPECT_FALSE(saver.probe(EstopLatch{}, &err));
  EXPECT_EQ(err, "disk full");
  EXPECT_TRUE(saver.failed());
  EXPECT_FALSE(saver.poll(EstopLatch{}, 0, &err));
  EXPECT_TRUE(saver.failed());
  store.fail = false;
  EXPECT_TRUE(saver.poll(EstopLatch{}, 0, &err));
  EXPECT_FALSE(saver.failed());
  const int saves = store.saves;
  EXPECT_TRUE(saver.poll(EstopLatch{}, 0, &err));
  EXPECT_EQ(store.saves, saves) << "no save without a change once it worked";
  store.fail = true;
  EXPECT_FALSE(saver.poll(EstopLatch{true, false}, 1, &err));
  EXPECT_TRUE(saver.failed());
}

class StoreFilesTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ =
        std::filesystem::path(::testing::TempDir()) /
        ("checkin_" + std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()));
    std::filesystem::remove_all(dir_);
    std::filesystem::create_directories(dir_);
    latch_ = (dir_ / "estop_latch").string();
  }
  void TearDown() override { std::filesystem::remove_all(dir_); }
  std::filesystem::path dir_;
  std::string latch_;
};

TEST_F(StoreFilesTest, when_a_directory_blocks_the_latch_file_expect_load_latched_and_save_failed) {
  std::filesystem::create_directories(latch_);
  FileEstopLatchStore store(latch_);
  const LatchLoadResult r = store.load();
  EXPECT_EQ(r.status, LatchLoadStatus::kCorrupt);
  EXPECT_TRUE(r.latch.latched());
  std::string err;
  EXPECT_FALSE(store.save(EstopLatch{}, &err));
  EXPECT_FALSE(err.empty());
}

TEST_F(StoreFilesTest,
       when_a_directory_blocks_the_temporary_file_expect_save_to_fail_and_the_old_latch_kept) {
  FileEstopLatchStore store(latch_);
  ASSERT_TRUE(store.save(EstopLatch{true, false}, nullptr));
  std::filesystem::create_directories(latch_ + ".tmp");
  std::string err;
  EXPECT_FALSE(store.save(EstopLatch{}, &err));
  EXPECT_NE(err.find(".tmp"), std::string::npos) << err;
  EXPECT_EQ(FileEstopLatchStore(latch_).load().latch, (EstopLatch{true, false}));
}

TEST_F(StoreFilesTest, when_the_marker_is_written_expect_present_until_removed) {
  RunMarker m(RunMarker::path_for_latch(latch_));
  EXPECT_EQ(m.path(), latch_ + ".running");
  EXPECT_FALSE(m.present());
  std::string err;
  ASSERT_TRUE(m.write(&err)) << err;
  EXPECT_TRUE(RunMarker(m.path()).present()) << "a second start sees the first run's marker";
  ASSERT_TRUE(m.remove(&err)) << err;
  EXPECT_FALSE(m.present());
  EXPECT_TRUE(m.remove(&err)) << "removing an absent marker is no error";
}

TEST_F(StoreFilesTest, when_the_marker_folder_is_missing_expect_write_to_fail) {
  RunMarker m((dir_ / "no_such_dir" / "estop_latch.running").string());
  std::string err;
  EXPECT_FALSE(m.write(&err));
  EXPECT_NE(err.find("no_such_dir"), std::string::npos) << err;
}

}  // namespace
}  // namespace satyrr::robot::safety::test
