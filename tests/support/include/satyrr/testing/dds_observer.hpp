#pragma once
// A test's own view of the system over real DDS: records every RobotState and HmiState the
// agents publish on a domain (with the test's receive time), and can publish TeleopCommand
// and OperatorControl as a third party (an intruding HMI, malformed commands).
#include <satyrr_msgs/HmiState.h>
#include <satyrr_msgs/LinkStats.h>
#include <satyrr_msgs/OperatorControl.h>
#include <satyrr_msgs/RobotState.h>
#include <satyrr_msgs/TeleopCommand.h>

#include <chrono>
#include <cstdint>
#include <functional>
#include <memory>
#include <mutex>
#include <satyrr_msgs/wire.hpp>
#include <vector>

#include "satyrr/dds/security_config.hpp"
#include "satyrr/testing/robot_state_record.hpp"
#include "satyrr/topics/topic.hpp"

namespace satyrr::testing {

struct HmiStateRecord {
  double t_s = 0.0;
  std::uint64_t session_id = 0;
  bool link_up = false;
  bool estop = false;
  double actuator_force_n[2] = {0.0, 0.0};
  double feedback_ramp = 0.0;
  double p_x_input_m = 0.0;
  double theta_h_rad = 0.0;
  std::uint32_t stop_reason = 0;
};

struct CommandRecord {
  double t_s = 0.0;
  std::uint64_t session_id = 0;
  std::uint32_t seq = 0;
  std::uint32_t mode = 0;  // TeleopCommand COMMAND_MODE_*
  double forward_velocity_mps = 0.0;
  double yaw_rate_radps = 0.0;
  double tilt_des_rad = 0.0;
  bool arm_request = false;
};

struct HmiPxRecord {
  double t_s = 0.0;
  double p_x_input_m = 0.0;
  double theta_h_rad = 0.0;
};

class DdsObserver {
 public:
  DdsObserver(int domain_id, const std::string& profiles_file);
  // With DDS Security (`security.enabled`): an endpoint its permissions refuse is not created
  // (command_writer_refused(); publishing then does nothing, a refused reader records nothing).
  // `participant_id` fixes its ports: one per observer of a process.
  DdsObserver(int domain_id, const std::string& profiles_file, const dds::SecurityConfig& security,
              int participant_id = 5,
              const std::string& robot_name = std::string(topics::kDefaultRobotName));
  // The topics of the robot named `robot_name` (dds.robot_name), no security.
  DdsObserver(int domain_id, const std::string& profiles_file, const std::string& robot_name,
              int participant_id);
  ~DdsObserver();

  double now_s() const;
  std::vector<RobotStateRecord> robot_states() const;
  std::vector<HmiStateRecord> hmi_states() const;
  std::vector<CommandRecord> commands() const;  // TeleopCommand as any subscriber sees it
  // Off: TeleopCommand samples are taken but not recorded (a flood of this observer's own).
  void record_commands(bool on);
  // Waits up to timeout_s for a RobotState satisfying pred; returns it (t_s < 0: none).
  RobotStateRecord wait_robot(const std::function<bool(const RobotStateRecord&)>& pred,
                              double timeout_s) const;
  HmiStateRecord wait_hmi(const std::function<bool(const HmiStateRecord&)>& pred,
                          double timeout_s) const;

  // Third-party publishing (an HMI of this test's own).
  void publish_command(satyrr::wire::TeleopCommand& cmd);
  // Publishes `n` commands 1 ms apart (a 1 kHz HMI stream): each is `cmd` with the next
  // sequence number (`seq` is advanced), forward velocity `v_mps` and arm request `arm`; as
  // an HMI does, every 50th command comes with the session's e-stop check-in (check_in).
  void publish_commands(satyrr::wire::TeleopCommand& cmd, std::uint32_t& seq, double v_mps,
                        bool arm, int n);
  // One OperatorControl of `session_id` (no e-stop, no reset, no enable): the robot's e-stop
  // check-in (nothing when DDS Security refused the writer).
  void check_in(std::uint64_t session_id);
  // publish_commands checks in (default) or not; when the last check-in was sent (now_s()
  // clock; < 0: none yet).
  void set_checking_in(bool on);
  double last_checkin_s() const;
  void publish_force_feedback(bool valid, double force_x_n, double torque_z_nm);
  // A third party's OperatorControl (reliable, transient local) and HMI-side LinkStats: the
  // header's stamps are set here, the rest is as given.
  void publish_operator_control(satyrr::wire::OperatorControl& m);
  void publish_link_stats(satyrr::wire::LinkStats& m);
  // DDS Security refused the OperatorControl DataWriter (known after the first publish).
  bool operator_control_writer_refused() const;
  // DDS Security refused this participant's TeleopCommand DataWriter (its permissions).
  bool command_writer_refused() const;
  // Readers of other participants matched by the TeleopCommand writer (0 when refused).
  int command_writer_matches() const;
  // Writers of other participants matched by the RobotState reader.
  int robot_state_reader_matches() const;
  // DDS Security: remote participants whose authentication failed, as this side saw it.
  std::uint64_t unauthenticated_participants() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace satyrr::testing
