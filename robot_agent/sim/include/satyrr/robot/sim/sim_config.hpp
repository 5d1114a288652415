#pragma once
// Settings of the plant simulation (the `sim:` section of robot_model.yaml, parsed by
// satyrr::robot_sim_config: satyrr/robot/sim/sim_config_yaml.hpp).
#include <cstdint>

#include "satyrr/robot/control/robot_model.hpp"

namespace satyrr::robot::sim {

// Which Plant implementation simulates the robot (plant.hpp).
enum class PlantBackend : std::uint8_t { kAnalytic, kMujoco };

// The MuJoCo plant's own settings (the `sim.mujoco:` section; satyrr::robot_sim_mujoco).
struct MujocoSimConfig {
  // MuJoCo step: the largest substep (each advance() takes ceil(dt / timestep_s) equal ones).
  // tests/sim_mujoco: 0.5 ms within 0.3 mm of 0.25 ms over a 4 m drive (1 ms: 0.8 mm).
  double timestep_s = 0.0005;
  double tyre_friction = 0.9;  // Coulomb coefficient, tyre on floor (slides beyond it)
  // Contact softness (MuJoCo solref: time constant, damping ratio); >= 2 timesteps.
  double contact_time_constant_s = 0.004;
  double contact_damping_ratio = 1.0;
  double torso_half_width_m = 0.10;  // torso box, across the track (roll contacts)
};

struct SimConfig {
  // Analytic (the fast default) or MuJoCo; chosen by devices.sim_plant in robot.yaml.
  PlantBackend backend = PlantBackend::kAnalytic;
  MujocoSimConfig mujoco;
  // The simulated robot's parameters (the `model:` section); the Plant multiplies body mass
  // and inertias by the mismatch scales below.
  control::RobotModel plant;
  double integration_rate_hz = 20000.0;  // RK4 substeps per second (>= 833 Hz, see sim_config.cpp)
  double actuation_delay_s = 0.0005;     // command -> torque at the shaft
  double wheel_viscous_friction_nm_s_per_rad = 0.005;
  double wheel_coulomb_friction_nm = 0.03;
  double hip_viscous_friction_nm_s_per_rad = 0.05;
  int encoder_counts_per_rev = 4096;    // 12-bit
  bool encoder_on_rotor = true;         // resolution divided by the gear ratio
  double imu_rate_hz = 200.0;           // VN-100 output rate, sample and hold
  double imu_pitch_noise_rad = 0.001;   // 1 sigma, white
  double imu_rate_noise_radps = 0.005;  // 1 sigma, white (pitch and yaw rate)
  std::uint64_t seed = 1;               // IMU noise: runs are reproducible
  double initial_pitch_rad = 0.0;
  double mass_scale = 1.0;     // plant body mass / model body mass
  double inertia_scale = 1.0;  // plant body inertias / model inertias
  // Ground contact (plant.hpp): the torso is a box from the hip axis up, the knees stick
  // forward of the hip-wheel line; points below the ground get a stiff spring-damper with
  // Coulomb friction.
  double body_top_above_hip_m = 0.25;  // torso top above the hip axis
  double body_half_depth_m = 0.08;     // torso half depth (fore-aft)
  double ground_stiffness_n_per_m = 500000.0;
  double ground_damping_n_s_per_m = 2000.0;
  double ground_friction = 0.6;  // Coulomb coefficient, body on floor

  // The plant model ("sim.plant.<field>") and every range of the `sim:` section; throws
  // std::invalid_argument naming the field and the value. Plant validates the config it is given.
  void validate() const;
};
// Every default, the plant equal to `model`.
SimConfig default_sim_config(const control::RobotModel& model);

}  // namespace satyrr::robot::sim
