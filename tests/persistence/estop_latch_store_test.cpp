#include "satyrr/robot/persistence/estop_latch_store.hpp"

#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "satyrr/robot/safety/safety_supervisor.hpp"

namespace satyrr::robot::persistence {
namespace {

using safety::SafetyConfig;
using safety::SafetyInput;
using safety::SafetyOutput;
using safety::SafetyReason;
using safety::SafetyState;
using safety::SafetySupervisor;

class LatchStoreTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ =
        std::filesystem::path(::testing::TempDir()) /
        ("latch_" + std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()));
    std::filesystem::remove_all(dir_);
    std::filesystem::create_directories(dir_);
    path_ = (dir_ / "estop_latch").string();
  }
  void TearDown() override { std::filesystem::remove_all(dir_); }
  void write_raw(const std::string& text) {
    std::ofstream f(path_, std::ios::binary | std::ios::trunc);
    f << text;
  }
  std::string read_raw() {
    std::ifstream f(path_, std::ios::binary);
    std::ostringstream ss;
    ss << f.rdbuf();
    return ss.str();
  }
  std::filesystem::path dir_;
  std::string path_;
};

TEST_F(LatchStoreTest, when_no_file_expect_missing_and_not_latched) {
  FileEstopLatchStore store(path_);
  const auto r = store.load();
  EXPECT_EQ(r.status, LatchLoadStatus::kMissing);
  EXPECT_FALSE(r.latch.latched());
}

TEST_F(LatchStoreTest, when_saved_expect_same_latch_loaded_for_every_combination) {
  FileEstopLatchStore store(path_);
  for (const EstopLatch l : {EstopLatch{false, false}, EstopLatch{true, false},
                             EstopLatch{false, true}, EstopLatch{true, true}}) {
    std::string err;
    ASSERT_TRUE(store.save(l, &err)) << err;
    const auto r = FileEstopLatchStore(path_).load();
    EXPECT_EQ(r.status, LatchLoadStatus::kOk);
    EXPECT_EQ(r.latch, l);
  }
  EXPECT_FALSE(std::filesystem::exists(path_ + ".tmp")) << "temporary renamed away";
}

TEST_F(LatchStoreTest, when_file_corrupt_expect_corrupt_and_latched_by_both) {
  FileEstopLatchStore store(path_);
  ASSERT_TRUE(store.save(EstopLatch{false, false}, nullptr));
  const std::string good = read_raw();
  std::string flipped = good;
  flipped[good.find("hmi 0") + 4] = '1';  // value changed, checksum not
  const std::string cases[] = {"", "garbage\n", good.substr(0, good.size() / 2), flipped,
                               good + "x"};
  for (const auto& text : cases) {
    write_raw(text);
    const auto r = store.load();
    EXPECT_EQ(r.status, LatchLoadStatus::kCorrupt) << "[" << text << "]";
    EXPECT_TRUE(r.latch.hmi && r.latch.local) << "[" << text << "]";
    EXPECT_FALSE(r.detail.empty());
  }
}

TEST_F(LatchStoreTest, when_latch_file_is_a_directory_expect_corrupt_not_crash) {
  std::filesystem::create_directories(path_);
  const auto r = FileEstopLatchStore(path_).load();
  EXPECT_EQ(r.status, LatchLoadStatus::kCorrupt);
  EXPECT_TRUE(r.latch.latched());
}

TEST_F(LatchStoreTest, when_folder_missing_expect_save_fails_with_error) {
  FileEstopLatchStore store((dir_ / "no_such_dir" / "latch").string());
  std::string err;
  EXPECT_FALSE(store.save(EstopLatch{true, false}, &err));
  EXPECT_NE(err.find("no_such_dir"), std::string::npos) << err;
}

TEST_F(LatchStoreTest, when_supervisor_latches_and_agent_restarts_expect_latch_restored) {
  FileEstopLatchStore store(path_);
  const SafetyConfig cfg;
  LatchLoadResult r0 = store.load();
  SafetySupervisor sup(cfg, r0.latch, r0.status == LatchLoadStatus::kCorrupt);
  EstopLatchSaver saver(store);
  SafetyInput in;
  in.devices.imu_age_s = 0.001;
  in.controller.ready = true;
  SafetyOutput out;
  in.now_mono_ns = 1'000'000;
  in.estop.local_estop = true;
  sup.step(in, out);
  std::string err;
  ASSERT_TRUE(saver.poll(out.latch, out.latch_version, &err)) << err;
  EXPECT_EQ(saver.saved_version(), out.latch_version);
  // Restart: a new supervisor from the stored latch.
  const LatchLoadResult r = FileEstopLatchStore(path_).load();
  ASSERT_EQ(r.status, LatchLoadStatus::kOk);
  SafetySupervisor restarted(cfg, r.latch, false);
  EXPECT_EQ(restarted.state(), SafetyState::kEstopped);
  EXPECT_EQ(restarted.reason(), SafetyReason::kEstopRestored);
}

TEST_F(LatchStoreTest, when_store_corrupt_expect_supervisor_latched_and_store_rewritten_valid) {
  write_raw("\x01\x02 not a latch");
  FileEstopLatchStore store(path_);
  const LatchLoadResult r = store.load();
  SafetySupervisor sup(SafetyConfig{}, r.latch, r.status == LatchLoadStatus::kCorrupt);
  EXPECT_EQ(sup.reason(), SafetyReason::kLatchStoreCorrupt);
  SafetyInput in;
  SafetyOutput out;
  sup.step(in, out);
  EstopLatchSaver saver(store);
  ASSERT_TRUE(saver.poll(out.latch, out.latch_version, nullptr));
  const LatchLoadResult again = store.load();
  EXPECT_EQ(again.status, LatchLoadStatus::kOk);
  EXPECT_TRUE(again.latch.hmi && again.latch.local);
}

// Counts saves, fails on request.
class FakeStore final : public EstopLatchStore {
 public:
  LatchLoadResult load() override { return {}; }
  bool save(const EstopLatch& l, std::string* error) override {
    ++saves;
    if (fail) {
      if (error) *error = "disk full";
      return false;
    }
    last = l;
    return true;
  }
  int saves = 0;
  bool fail = false;
  EstopLatch last;
};

TEST(EstopLatchSaver, when_version_unchanged_expect_no_save_and_failed_save_retried) {
  FakeStore fake;
  EstopLatchSaver saver(fake);
  EXPECT_TRUE(saver.poll(EstopLatch{}, 0, nullptr));
  EXPECT_EQ(fake.saves, 0);
  fake.fail = true;
  std::string err;
  EXPECT_FALSE(saver.poll(EstopLatch{true, false}, 1, &err));
  EXPECT_EQ(err, "disk full");
  fake.fail = false;
  EXPECT_TRUE(saver.poll(EstopLatch{true, false}, 1, nullptr));
  EXPECT_EQ(fake.saves, 2);
  EXPECT_TRUE(fake.last.hmi);
  EXPECT_TRUE(saver.poll(EstopLatch{true, false}, 1, nullptr));
  EXPECT_EQ(fake.saves, 2);
}

}  // namespace
}  // namespace satyrr::robot::persistence
