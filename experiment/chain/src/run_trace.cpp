// The per-run trace: CSV rows and a bag of the run's wire messages (the recorder's format,
// with the IDL definitions the recorder embeds, so satyrr_bag info / export read it).
#include <cstdio>
#include <sstream>

#include "satyrr/experiment/experiment_run.hpp"
#include "satyrr/recorder/bag_writer.hpp"
#include "satyrr/recorder/project_topics.hpp"
#include "satyrr/topics/topic_table.hpp"

namespace satyrr::experiment {

std::string trace_csv(const std::vector<TraceRow>& trace) {
  std::string s;
  s.reserve(trace.size() * 300 + 512);
  s.append(
      "t_s,x_m,y_m,yaw_rad,pitch_rad,speed_mps,odo_x_m,odo_y_m,est_x_m,est_speed_mps,est_pitch_rad,"
      "des_x_m,"
      "des_speed_mps,des_tilt_rad,des_yaw_rate_radps,wheel_torque_l_nm,wheel_torque_r_nm,hip_"
      "torque_l_nm,"
      "hip_torque_r_nm,pilot_cop_x_m,pilot_lean_m,pilot_twist_rad,theta_h_rad,cmd_speed_mps,cmd_"
      "yaw_rate_radps,"
      "cmd_tilt_rad,wish_speed_mps,wish_yaw_rate_radps,safety_state\n");
  char line[1024];
  for (const TraceRow& r : trace) {
    std::snprintf(line, sizeof line,
                  "%.5f,%.5f,%.5f,%.5f,%.5f,%.5f,%.5f,%.5f,%.5f,%.5f,%.5f,%.5f,%.5f,%.5f,%.5f,%.4f,"
                  "%.4f,%.4f,%.4f,"
                  "%.5f,%.5f,%.5f,%.5f,%.5f,%.5f,%.5f,%.5f,%.5f,%d\n",
                  r.t_s, r.x_m, r.y_m, r.yaw_rad, r.pitch_rad, r.speed_mps, r.odo_x_m, r.odo_y_m,
                  r.est_x_m, r.est_speed_mps, r.est_pitch_rad, r.des_x_m, r.des_speed_mps,
                  r.des_tilt_rad, r.des_yaw_rate_radps, r.wheel_torque_l_nm, r.wheel_torque_r_nm,
                  r.hip_torque_l_nm, r.hip_torque_r_nm, r.pilot_cop_x_m, r.pilot_lean_m,
                  r.pilot_twist_rad, r.theta_h_rad, r.cmd_speed_mps, r.cmd_yaw_rate_radps,
                  r.cmd_tilt_rad, r.wish_speed_mps, r.wish_yaw_rate_radps, r.safety_state);
    s.append(line);
  }
  return s;
}

std::string write_trace_bag(const RunOutput& out, const std::string& dir) {
  // By TraceTopic: the bag's topic index is the enum's value.
  static const topics::Topic* const kTopics[kTraceTopics] = {
      &topics::kTeleopCommand, &topics::kOperatorControl, &topics::kRobotState, &topics::kHmiState};
  std::vector<recorder::BagTopic> topics;
  for (const topics::Topic* row : kTopics) {
    const recorder::ProjectTopic* found = nullptr;
    for (const auto& t : recorder::project_topics()) {
      if (t.name == row->name) found = &t;
    }
    if (found == nullptr) return std::string("no project topic ") + row->name;
    // No DDS QoS was offered: the harness's transport model stands in for the link; its one
    // robot has the default name.
    topics.push_back({topics::dds_name(*row), found->type, "[]", found->idl_definition});
  }
  recorder::BagWriter w;
  std::string error;
  if (!w.open({dir, 256u << 20}, topics, error)) return error;
  for (std::size_t i = 0; i < out.wire.size(); ++i) {
    const auto& [topic, bytes] = out.wire[i];
    const std::int64_t stamp = out.wire_stamp_ns[i];
    if (w.write(static_cast<std::size_t>(topic), stamp, stamp, bytes.data(), bytes.size()) !=
        recorder::BagStatus::kOk) {
      return w.last_error();
    }
    if (i % 5000 == 4999 && w.commit() != recorder::BagStatus::kOk) return w.last_error();
  }
  if (w.close() != recorder::BagStatus::kOk) return w.last_error();
  return {};
}

}  // namespace satyrr::experiment
