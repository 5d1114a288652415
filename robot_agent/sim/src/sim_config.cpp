#include "satyrr/robot/sim/sim_config.hpp"

#include <limits>

#include "satyrr/common/field_check.hpp"

namespace satyrr::robot::sim {

SimConfig default_sim_config(const control::RobotModel& model) {
  SimConfig c;
  c.plant = model;
  return c;
}

void SimConfig::validate() const {
  plant.validate("sim.plant");
  const FieldCheck f("sim");
  // >= one RK4 step per 833 Hz robot tick: tests/experiment/plant_rate_convergence_test shows
  // a course-like run at 833 Hz within 0.6 mm of 20 kHz (the bound was 10 kHz by habit).
  f.range("integration_rate_hz", integration_rate_hz, Range::closed(833.0, 1e6));
  f.range("actuation_delay_s", actuation_delay_s, Range::closed(0.0, 0.03));
  f.range("wheel_viscous_friction_nm_s_per_rad", wheel_viscous_friction_nm_s_per_rad,
          Range::non_negative());
  f.range("wheel_coulomb_friction_nm", wheel_coulomb_friction_nm, Range::non_negative());
  f.range("hip_viscous_friction_nm_s_per_rad", hip_viscous_friction_nm_s_per_rad,
          Range::non_negative());
  f.range("encoder_counts_per_rev", std::int64_t{encoder_counts_per_rev}, 16, 1 << 24);
  f.range("imu_rate_hz", imu_rate_hz, Range::closed(1.0, 2000.0));
  f.range("imu_pitch_noise_rad", imu_pitch_noise_rad, Range::non_negative());
  f.range("imu_rate_noise_radps", imu_rate_noise_radps, Range::non_negative());
  constexpr auto kMaxSeed = static_cast<std::uint64_t>(std::numeric_limits<std::int64_t>::max());
  f.require(seed <= kMaxSeed, "seed", "must be in [0, " + std::to_string(kMaxSeed) + "]");
  f.range("initial_pitch_rad", initial_pitch_rad, Range::closed(-0.5, 0.5));
  f.range("mass_scale", mass_scale, Range::closed(0.5, 2.0));
  f.range("inertia_scale", inertia_scale, Range::closed(0.5, 2.0));
  f.range("body_top_above_hip_m", body_top_above_hip_m, Range::closed(0.0, 2.0));
  f.range("body_half_depth_m", body_half_depth_m, Range::closed(0.0, 1.0));
  f.range("ground_stiffness_n_per_m", ground_stiffness_n_per_m, Range::closed(1000.0, 1e6));
  f.range("ground_damping_n_s_per_m", ground_damping_n_s_per_m, Range::closed(0.0, 1e4));
  f.range("ground_friction", ground_friction, Range::closed(0.0, 2.0));
  const FieldCheck mj("sim.mujoco");
  mj.range("timestep_s", mujoco.timestep_s, Range::closed(1e-5, 0.002));
  mj.range("tyre_friction", mujoco.tyre_friction, Range::closed(0.0, 3.0));
  mj.range("contact_time_constant_s", mujoco.contact_time_constant_s,
           Range::closed(2.0 * mujoco.timestep_s, 0.1));
  mj.range("contact_damping_ratio", mujoco.contact_damping_ratio, Range::closed(0.1, 10.0));
  mj.range("torso_half_width_m", mujoco.torso_half_width_m, Range::closed(0.01, 1.0));
}

}  // namespace satyrr::robot::sim
