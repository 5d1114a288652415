// The motor manager drives the satyrr_sim_motors process over vcan0 through enable -> run
// -> shutdown (label socketcan). A third socket records every frame on the bus; the test
// asserts the frame sequence and the counters, not timing. Reply deadline 1 s (slow guest).
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdio>
#include <string>
#include <vector>

#include "satyrr/common/clock.hpp"
#include "satyrr/robot_io/mini_cheetah_motor_set.hpp"
#include "socketcan_support.hpp"

using namespace satyrr::robot_io;
using satyrr::robot::DeviceStatus;
using satyrr::robot::MotorSetCommand;
using satyrr::robot::MotorSetReading;

namespace {

struct SimProcess {
  pid_t pid = -1;
  FILE* out = nullptr;
  std::string log;
  explicit SimProcess(std::vector<std::string> extra) {
    const char* exe = std::getenv("SATYRR_SIM_MOTORS");
    if (exe == nullptr) return;
    int fds[2];
    if (::pipe(fds) != 0) return;
    pid = ::fork();
    if (pid == 0) {
      ::dup2(fds[1], 1);
      ::close(fds[0]);
      std::vector<std::string> args{exe,     "--interface",          "vcan0", "--period-s",
                                    "0.001", "--firmware-timeout-s", "0"};
      args.insert(args.end(), extra.begin(), extra.end());
      std::vector<char*> argv;
      for (auto& a : args) argv.push_back(a.data());
      argv.push_back(nullptr);
      ::execv(exe, argv.data());
      ::_exit(127);
    }
    ::close(fds[1]);
    out = ::fdopen(fds[0], "r");
  }
  bool wait_ready() {
    char line[256];
    return out != nullptr && std::fgets(line, sizeof line, out) != nullptr &&
           std::string(line) == "ready\n";
  }
  // SIGTERM, then collect the counters it prints; returns its exit status.
  int stop() {
    if (pid <= 0) return -1;
    ::kill(pid, SIGTERM);
    char line[256];
    while (out && std::fgets(line, sizeof line, out)) log += line;
    int status = 0;
    ::waitpid(pid, &status, 0);
    pid = -1;
    if (out) std::fclose(out);
    out = nullptr;
    return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  }
  ~SimProcess() { stop(); }
};

MotorManagerConfig config() {
  MotorManagerConfig c;
  const char* names[] = {"hip_left", "hip_right", "wheel_left", "wheel_right"};
  for (std::size_t i = 0; i < 4; ++i) {
    c.motors[i].name = names[i];
    c.motors[i].can_id = static_cast<std::uint32_t>(i + 1);
  }
  c.bus_name = "vcan0";
  c.cycle_rate_hz = 0.5;  // the budget/deadline bound only; cycles run back to back here
  c.reply_deadline_s = 1.0;
  c.enable_reply_timeout_s = 1.0;
  return c;
}

// Collects what the monitor socket has queued (its receive buffer holds only a few
// hundred frames, so the test drains it every cycle), waiting up to wait_ns for more.
void collect(SocketCanBus& monitor, std::vector<CanFrame>& frames, std::int64_t wait_ns) {
  CanFrame f;
  while (monitor.receive(f, satyrr::mono_now_ns() + wait_ns) == CanIoStatus::kOk)
    frames.push_back(f);
}

bool is_reply_from(const CanFrame& f, std::uint8_t id) {
  return f.id == 0 && f.dlc == 6 && f.data[0] == id;
}
bool is_special_to(const CanFrame& f, std::uint32_t id, SpecialFrame k) {
  SpecialFrame got{};
  return f.id == id && is_special(f, got) && got == k;
}

}  // namespace

TEST(SimMotorsOverVcan, when_enable_run_shutdown_expect_frame_sequence_and_counters) {
  SATYRR_OPEN_BUS_OR_SKIP(monitor);
  SATYRR_OPEN_BUS_OR_SKIP(bus, std::vector<CanFilter>{{0, 0x7FF}});
  SimProcess sim({});
  ASSERT_TRUE(sim.wait_ready()) << "satyrr_sim_motors did not start (SATYRR_SIM_MOTORS set?)";
  MiniCheetahMotorSet motors(*bus, config());
  motors.enable();
  constexpr int kCycles = 40;
  MotorSetCommand cmd;
  cmd.motors[2].torque_ff_nm = 1.0;   // wheel_left spins forward
  cmd.motors[3].torque_ff_nm = -1.0;  // wheel_right backward
  MotorSetReading reading;
  std::vector<CanFrame> frames;
  for (int k = 0; k < kCycles; ++k) {
    collect(*monitor, frames, 0);
    ASSERT_EQ(motors.cycle(cmd, satyrr::mono_now_ns(), reading), DeviceStatus::kOk)
        << "cycle " << k;
    for (std::size_t i = 0; i < 4; ++i)
      ASSERT_TRUE(reading.motors[i].fresh) << "cycle " << k << " motor " << i;
  }
  motors.disable();
  collect(*monitor, frames, 1'000'000'000);
  ASSERT_EQ(sim.stop(), 0);

  // enable: enter motor mode, reply, motor by motor
  ASSERT_GE(frames.size(), 8U);
  for (std::uint8_t i = 0; i < 4; ++i) {
    EXPECT_TRUE(is_special_to(frames[2 * i], i + 1U, SpecialFrame::kEnterMotorMode))
        << "frame " << 2 * i;
    EXPECT_TRUE(is_reply_from(frames[2 * i + 1], i + 1)) << "frame " << 2 * i + 1;
  }
  // run: commands go out 1,2,3,4 every cycle; one reply per command
  ASSERT_EQ(frames.size(), 8U + 8U * kCycles + 16U) << "frames seen on vcan0";
  std::size_t pos = 8, commands = 0, replies = 0;
  const std::size_t run_end = frames.size() - 16;
  for (; pos < run_end; ++pos) {
    if (frames[pos].id == 0) {
      ++replies;
    } else {
      EXPECT_EQ(frames[pos].id, commands % 4 + 1) << "command order at frame " << pos;
      ++commands;
    }
  }
  EXPECT_EQ(commands, 4U * kCycles);
  EXPECT_EQ(replies, 4U * kCycles);
  // shutdown: a zero command to each motor, then exit motor mode, each answered
  for (std::uint8_t i = 0; i < 4; ++i) {
    EXPECT_EQ(frames[run_end + 2 * i], encode_command(i + 1U, {}, MotorRanges{}))
        << "zero command " << int{i};
    EXPECT_TRUE(is_reply_from(frames[run_end + 2 * i + 1], i + 1));
    EXPECT_TRUE(is_special_to(frames[run_end + 8 + 2 * i], i + 1U, SpecialFrame::kExitMotorMode));
    EXPECT_TRUE(is_reply_from(frames[run_end + 8 + 2 * i + 1], i + 1));
  }
  for (auto m : {satyrr::robot::Motor::kHipLeft, satyrr::robot::Motor::kWheelRight}) {
    EXPECT_EQ(motors.stats(m).missed_replies, 0U);
    EXPECT_EQ(motors.stats(m).replies, 1U + kCycles + 2U);
    EXPECT_EQ(motors.stats(m).commands_sent, 1U + kCycles + 2U);
  }
  // the simulated joints obeyed the torque: wheels turn in opposite directions
  EXPECT_GT(reading.motors[2].velocity_radps, 0.0);
  EXPECT_LT(reading.motors[3].velocity_radps, 0.0);
  // the process saw it all: 1 enter, 40 + 1 commands, 1 exit per motor, left motor mode
  for (int id = 1; id <= 4; ++id) {
    const std::string expect =
        "motor " + std::to_string(id) + " frames=43 commands=41 enters=1 exits=1 zeros=0";
    EXPECT_NE(sim.log.find(expect), std::string::npos) << sim.log;
  }
  EXPECT_EQ(sim.log.find("motor_mode=1"), std::string::npos) << sim.log;
}

TEST(SimMotorsOverVcan, when_motor_process_stops_answering_expect_fault_within_three_cycles) {
  SATYRR_OPEN_BUS_OR_SKIP(bus, std::vector<CanFilter>{{0, 0x7FF}});
  SimProcess sim({"--silent-id", "2", "--silent-after", "5"});
  ASSERT_TRUE(sim.wait_ready()) << "satyrr_sim_motors did not start (SATYRR_SIM_MOTORS set?)";
  MiniCheetahMotorSet motors(*bus, config());
  motors.enable();
  MotorSetReading reading;
  for (int k = 0; k < 5; ++k)
    ASSERT_EQ(motors.cycle({}, satyrr::mono_now_ns(), reading), DeviceStatus::kOk);
  // hip_right (id 2) is silent from its 6th command on
  EXPECT_EQ(motors.cycle({}, satyrr::mono_now_ns(), reading), DeviceStatus::kDegraded);
  EXPECT_EQ(motors.cycle({}, satyrr::mono_now_ns(), reading), DeviceStatus::kDegraded);
  EXPECT_EQ(motors.cycle({}, satyrr::mono_now_ns(), reading), DeviceStatus::kFault);
  EXPECT_EQ(reading.motor_faults[1], satyrr::robot::kMotorFaultNoReply);
  EXPECT_EQ(reading.missed_replies[1], 3U);
  EXPECT_EQ(reading.motor_faults[0] | reading.motor_faults[2] | reading.motor_faults[3], 0U);
  EXPECT_EQ(reading.missed_replies[0] + reading.missed_replies[2] + reading.missed_replies[3], 0U);
  motors.disable();
  ASSERT_EQ(sim.stop(), 0);
  EXPECT_NE(sim.log.find("dropped_replies="), std::string::npos);
}
