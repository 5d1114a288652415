#include "satyrr/robot/sim/sim_config_yaml.hpp"

namespace satyrr::robot::sim {

using config::Range;

SimConfig parse_sim_config(config::ConfigSection s, const control::RobotModel& model) {
  SimConfig c = default_sim_config(model);
  c.integration_rate_hz = s.number("integration_rate_hz", c.integration_rate_hz, Range::closed(833.0, 1e6));
  c.actuation_delay_s = s.number("actuation_delay_s", c.actuation_delay_s, Range::closed(0.0, 0.03));
  c.wheel_viscous_friction_nm_s_per_rad =
      s.number("wheel_viscous_friction_nm_s_per_rad", c.wheel_viscous_friction_nm_s_per_rad, Range::non_negative());
  c.wheel_coulomb_friction_nm = s.number("wheel_coulomb_friction_nm", c.wheel_coulomb_friction_nm, Range::non_negative());
  c.hip_viscous_friction_nm_s_per_rad =
      s.number("hip_viscous_friction_nm_s_per_rad", c.hip_viscous_friction_nm_s_per_rad, Range::non_negative());
  c.encoder_counts_per_rev = static_cast<int>(s.integer("encoder_counts_per_rev", c.encoder_counts_per_rev, 16, 1 << 24));
  c.encoder_on_rotor = s.boolean("encoder_on_rotor", c.encoder_on_rotor);
  c.imu_rate_hz = s.number("imu_rate_hz", c.imu_rate_hz, Range::closed(1.0, 2000.0));
  c.imu_pitch_noise_rad = s.number("imu_pitch_noise_rad", c.imu_pitch_noise_rad, Range::non_negative());
  c.imu_rate_noise_radps = s.number("imu_rate_noise_radps", c.imu_rate_noise_radps, Range::non_negative());
  c.seed = static_cast<std::uint64_t>(s.integer("seed", 1, 0, INT64_MAX));
  c.initial_pitch_rad = s.number("initial_pitch_rad", c.initial_pitch_rad, Range::closed(-0.5, 0.5));
  c.mass_scale = s.number("mass_scale", c.mass_scale, Range::closed(0.5, 2.0));
  c.inertia_scale = s.number("inertia_scale", c.inertia_scale, Range::closed(0.5, 2.0));
  auto g = s.section("ground");
  c.body_top_above_hip_m = g.number("body_top_above_hip_m", c.body_top_above_hip_m, Range::closed(0.0, 2.0));
  c.body_half_depth_m = g.number("body_half_depth_m", c.body_half_depth_m, Range::closed(0.0, 1.0));
  c.ground_stiffness_n_per_m = g.number("stiffness_n_per_m", c.ground_stiffness_n_per_m, Range::closed(1000.0, 1e6));
  c.ground_damping_n_s_per_m = g.number("damping_n_s_per_m", c.ground_damping_n_s_per_m, Range::closed(0.0, 1e4));
  c.ground_friction = g.number("friction", c.ground_friction, Range::closed(0.0, 2.0));
  g.finish();
  auto mj = s.section("mujoco");
  MujocoSimConfig& m = c.mujoco;
  m.timestep_s = mj.number("timestep_s", m.timestep_s, Range::closed(1e-5, 0.002));
  m.tyre_friction = mj.number("tyre_friction", m.tyre_friction, Range::closed(0.0, 3.0));
  m.contact_time_constant_s =
      mj.number("contact_time_constant_s", m.contact_time_constant_s, Range::closed(2e-5, 0.1));
  m.contact_damping_ratio =
      mj.number("contact_damping_ratio", m.contact_damping_ratio, Range::closed(0.1, 10.0));
  m.torso_half_width_m =
      mj.number("torso_half_width_m", m.torso_half_width_m, Range::closed(0.01, 1.0));
  mj.finish();
  s.finish();
  return config::validated(s, c);
}

}  // namespace satyrr::robot::sim
