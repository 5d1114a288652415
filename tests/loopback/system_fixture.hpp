#pragma once
// Whole-system test fixture: robot_agent and hmi_agent as processes over real Fast DDS with
// the simulated robot in lock-step, plus the test's own DDS observer of RobotState/HmiState.
#include <gtest/gtest.h>

#include <csignal>
#include <fstream>
#include <memory>
#include <satyrr_msgs/wire.hpp>
#include <string>
#include <vector>

#include "satyrr/testing/dds_observer.hpp"
#include "satyrr/testing/process.hpp"

namespace satyrr::testing {

inline constexpr double kDeg = 3.14159265358979 / 180.0;

class SystemFixture {
 public:
  explicit SystemFixture(int domain_id)
      : dir_(make_temp_dir("system")),
        domain_(std::to_string(domain_id)),
        observer_(domain_id, SATYRR_PROFILES_FILE) {}
  // Its observer follows the robot named `robot_name` (dds.robot_name).
  SystemFixture(int domain_id, const std::string& robot_name)
      : dir_(make_temp_dir("system")),
        domain_(std::to_string(domain_id)),
        observer_(domain_id, SATYRR_PROFILES_FILE, robot_name, 5) {}

  std::unique_ptr<ChildProcess> start_robot(const std::vector<std::string>& extra = {},
                                            const std::string& tag = "robot") {
    return start_robot_in(dir_, extra, tag);
  }
  // A robot with its own state folder (latch store, run marker): robots beside each other.
  std::unique_ptr<ChildProcess> start_robot_in(const std::string& state_dir,
                                               const std::vector<std::string>& extra,
                                               const std::string& tag) {
    std::vector<std::string> args = {"-c",
                                     SATYRR_CONFIG_DIR "/robot.yaml",
                                     "--domain-id",
                                     domain_,
                                     "-q",
                                     "--state-dir",
                                     state_dir,
                                     "--summary-file",
                                     dir_ + "/" + tag + "_summary.yaml"};
    args.insert(args.end(), extra.begin(), extra.end());
    return std::make_unique<ChildProcess>(SATYRR_ROBOT_AGENT, args, dir_ + "/" + tag);
  }
  // The scripted operator driving at `speed_mps` once armed.
  std::unique_ptr<ChildProcess> start_hmi(const std::vector<std::string>& extra = {},
                                          const std::string& tag = "hmi") {
    std::vector<std::string> args = {"-c",
                                     SATYRR_CONFIG_DIR "/hmi.yaml",
                                     "--domain-id",
                                     domain_,
                                     "-q",
                                     "--summary-file",
                                     dir_ + "/" + tag + "_summary.yaml"};
    args.insert(args.end(), extra.begin(), extra.end());
    return std::make_unique<ChildProcess>(SATYRR_HMI_AGENT, args, dir_ + "/" + tag);
  }
  static std::vector<std::string> scripted_speed(double speed_mps) {
    return {"--set", "input=scripted", "--set",
            "script.points=[{t_s: 0, forward_velocity_mps: " + std::to_string(speed_mps) + "}]"};
  }
  std::string fifo(const std::string& tag) const { return dir_ + "/" + tag + ".fifo"; }
  static void say(const std::string& fifo_path, const std::string& word) {
    std::ofstream f(fifo_path);
    f << word << "\n";
  }

  DdsObserver& observer() { return observer_; }
  const std::string& dir() const { return dir_; }

  // Waits for a robot state (RobotState SAFETY_STATE_*) from now on.
  RobotStateRecord wait_state(std::uint32_t state, double timeout_s) {
    const double from = observer_.now_s();
    return observer_.wait_robot(
        [&](const RobotStateRecord& r) { return r.t_s >= from && r.state == state; }, timeout_s);
  }
  double max_abs_pitch_since(double t_s) const {
    double m = 0.0;
    for (const auto& r : observer_.robot_states()) {
      if (r.t_s >= t_s) m = std::max(m, std::abs(r.pitch_rad));
    }
    return m;
  }

 private:
  std::string dir_;
  std::string domain_;
  DdsObserver observer_;
};

}  // namespace satyrr::testing
