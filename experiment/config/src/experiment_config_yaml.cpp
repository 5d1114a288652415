#include "satyrr/experiment/experiment_config_yaml.hpp"

#include <filesystem>

#include "satyrr/common/config_reader.hpp"

namespace satyrr::experiment {

using config::ConfigSection;
using config::Range;

namespace {

std::string relative_to(const std::string& file, const std::string& p) {
  if (p.empty() || std::filesystem::path(p).is_absolute()) return p;
  return std::filesystem::absolute(std::filesystem::path(file).parent_path() / p)
      .lexically_normal()
      .string();
}

PilotParams parse_pilot(ConfigSection s) {
  PilotParams p;
  p.perception_delay_s =
      s.number("perception_delay_s", p.perception_delay_s, Range::closed(0.0, 1.5));
  p.pose_noise_m = s.number("pose_noise_m", p.pose_noise_m, Range::closed(0.0, 0.5));
  p.yaw_noise_rad = s.number("yaw_noise_rad", p.yaw_noise_rad, Range::closed(0.0, 0.5));
  p.prediction_s = s.number("prediction_s", p.prediction_s, Range::closed(0.0, 2.0));
  p.start_delay_s = s.number("start_delay_s", p.start_delay_s, Range::closed(-0.5, 2.0));
  p.speed_gain_per_s = s.number("speed_gain_per_s", p.speed_gain_per_s, Range::closed(0.05, 20.0));
  p.max_lean_m = s.number("max_lean_m", p.max_lean_m, Range::closed(0.0, 1.0));
  p.max_twist_rad = s.number("max_twist_rad", p.max_twist_rad, Range::closed(0.0, 1.5));
  p.lean_noise_m = s.number("lean_noise_m", p.lean_noise_m, Range::closed(0.0, 0.1));
  p.twist_noise_rad = s.number("twist_noise_rad", p.twist_noise_rad, Range::closed(0.0, 0.5));
  p.reaction_lag_s = s.number("reaction_lag_s", p.reaction_lag_s, Range::closed(0.0, 1.0));
  p.lean_bandwidth_hz =
      s.number("lean_bandwidth_hz", p.lean_bandwidth_hz, Range::closed(0.1, 20.0));
  p.twist_bandwidth_hz =
      s.number("twist_bandwidth_hz", p.twist_bandwidth_hz, Range::closed(0.1, 20.0));
  p.hand_lag_s = s.number("hand_lag_s", p.hand_lag_s, Range::closed(0.0, 1.0));
  p.variability = s.number("variability", p.variability, Range::closed(0.0, 0.5));
  ConfigSection pl = s.section("planner");
  p.planner.cruise_speed_mps =
      pl.number("cruise_speed_mps", p.planner.cruise_speed_mps, Range::closed(0.05, 3.0));
  p.planner.lateral_accel_mps2 =
      pl.number("lateral_accel_mps2", p.planner.lateral_accel_mps2, Range::closed(0.05, 10.0));
  p.planner.lookahead_m = pl.number("lookahead_m", p.planner.lookahead_m, Range::closed(0.1, 5.0));
  p.planner.preview_m = pl.number("preview_m", p.planner.preview_m, Range::closed(0.0, 5.0));
  p.planner.gate_offset_m =
      pl.number("gate_offset_m", p.planner.gate_offset_m, Range::closed(0.0, 2.0));
  p.planner.gate_half_length_m =
      pl.number("gate_half_length_m", p.planner.gate_half_length_m, Range::closed(0.0, 1.0));
  p.planner.run_out_m = pl.number("run_out_m", p.planner.run_out_m, Range::closed(0.0, 10.0));
  pl.finish();
  s.finish();
  return config::validated(s, p);
}

}  // namespace

HarnessConfig load_harness_config(const std::string& path) {
  ConfigSection root = ConfigSection::load_file(path);
  HarnessConfig c;
  c.robot_config = relative_to(path, root.string("robot_config", "../config/robot.yaml"));
  c.hmi_config = relative_to(path, root.string("hmi_config", "../config/hmi.yaml"));
  c.pilot_a_profile =
      relative_to(path, root.string("pilot_a_profile", "../config/pilots/pilot_a.yaml"));
  c.pilot_b_profile =
      relative_to(path, root.string("pilot_b_profile", "../config/pilots/pilot_b.yaml"));
  c.course_straight = relative_to(path, root.string("course_straight", "straight_line.yaml"));
  c.course_cone = relative_to(path, root.string("course_cone", "three_cone_weave.yaml"));
  c.plant_integration_rate_hz = root.number("plant_integration_rate_hz",
                                            c.plant_integration_rate_hz, Range::closed(833.0, 1e6));
  ConfigSection t = root.section("transport");
  c.transport.delay_s = t.number("delay_s", c.transport.delay_s, Range::closed(0.0, 0.2));
  c.transport.jitter_s = t.number("jitter_s", c.transport.jitter_s, Range::closed(0.0, 0.1));
  c.transport.loss_probability =
      t.number("loss_probability", c.transport.loss_probability, Range::closed(0.0, 0.9));
  t.finish();
  ConfigSection pilots = root.section("pilots");
  c.pilot_a_hmi = parse_pilot(pilots.section("pilot_a_hmi"));
  c.pilot_a_joystick = parse_pilot(pilots.section("pilot_a_joystick"));
  c.pilot_b_hmi = parse_pilot(pilots.section("pilot_b_hmi"));
  pilots.finish();
  ConfigSection po = root.section("paper_oscillation");
  c.paper_oscillation_actuation_delay_s = po.number(
      "actuation_delay_s", c.paper_oscillation_actuation_delay_s, Range::closed(0.0, 0.03));
  c.paper_oscillation_wheel_coulomb_nm = po.number(
      "wheel_coulomb_friction_nm", c.paper_oscillation_wheel_coulomb_nm, Range::closed(0.0, 5.0));
  po.finish();
  root.finish();
  return config::validated(root, c);
}

Course load_course(const std::string& path) {
  ConfigSection root = ConfigSection::load_file(path);
  Course c;
  c.name = root.string("name", "");
  c.finish_x_m = root.number("finish_x_m", c.finish_x_m, Range::closed(0.5, 50.0));
  c.countdown_s = root.number("countdown_s", c.countdown_s, Range::closed(0.0, 10.0));
  c.timeout_s = root.number("timeout_s", c.timeout_s, Range::closed(1.0, 300.0));
  c.settle_after_line_s =
      root.number("settle_after_line_s", c.settle_after_line_s, Range::closed(0.0, 10.0));
  const std::vector<double> rx =
      root.numbers("region_x_m", {c.region_x_min_m, c.region_x_max_m}, 2);
  const std::vector<double> ry =
      root.numbers("region_y_m", {c.region_y_min_m, c.region_y_max_m}, 2);
  c.region_x_min_m = rx[0];
  c.region_x_max_m = rx[1];
  c.region_y_min_m = ry[0];
  c.region_y_max_m = ry[1];
  c.cone_radius_m = root.number("cone_radius_m", c.cone_radius_m, Range::closed(0.0, 1.0));
  c.footprint_radius_m =
      root.number("footprint_radius_m", c.footprint_radius_m, Range::closed(0.0, 1.0));
  c.unstable_pitch_rad =
      root.number("unstable_pitch_rad", c.unstable_pitch_rad, Range::closed(0.05, 1.5));
  std::vector<ConfigSection> cones = root.sections("cones");
  if (cones.size() > static_cast<std::size_t>(kMaxCones)) {
    root.fail("cones", "at most 8 cones");
  }
  for (ConfigSection& s : cones) {
    Cone& k = c.cones[static_cast<std::size_t>(c.cone_count++)];
    k.x_m = s.required_number("x_m");
    k.y_m = s.required_number("y_m");
    const std::string side = s.choice("pass", "either", {"left", "right", "either"});
    k.pass_side = side == "left" ? 1 : side == "right" ? -1 : 0;
    s.finish();
  }
  root.finish();
  return config::validated(root, c);
}

}  // namespace satyrr::experiment
