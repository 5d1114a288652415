#pragma once
// Settings of the plant simulation (the `sim:` section of robot_model.yaml, parsed by
// satyrr::robot_sim_config: satyrr/robot/sim/sim_config_yaml.hpp). Each key is written once,
// in the field table below (satyrr/common/config_fields.hpp); the member initialisers are
// the defaults.
#include <cstdint>
#include <limits>

#include "satyrr/common/config_fields.hpp"
#include "satyrr/common/range.hpp"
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
  double integration_rate_hz = 20000.0;  // RK4 substeps per second (>= 833 Hz, see below)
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

// The `sim.mujoco:` section.
template <class V, fields::Of<MujocoSimConfig> C>
void visit_fields(V& v, C& c) {
  v.number("timestep_s", c.timestep_s, Range::closed(1e-5, 0.002),
           "MuJoCo step: 0.5 ms within 0.3 mm of 0.25 ms over a 4 m drive (tests/sim_mujoco)");
  v.number("tyre_friction", c.tyre_friction, Range::closed(0.0, 3.0),
           "Coulomb coefficient, tyre on floor (the tyre slides beyond it)");
  v.number("contact_time_constant_s", c.contact_time_constant_s, Range::closed(2e-5, 0.1),
           "contact softness (MuJoCo solref time constant), at least 2 timesteps");
  v.number("contact_damping_ratio", c.contact_damping_ratio, Range::closed(0.1, 10.0),
           "contact damping ratio (MuJoCo solref)");
  v.number("torso_half_width_m", c.torso_half_width_m, Range::closed(0.01, 1.0),
           "torso box, across the track (roll contacts)");
}
// A contact softer than two steps is not resolved by the integrator.
void check_rules(const MujocoSimConfig& c, const fields::RuleCheck& r);

// The `sim:` section (the plant model is the `model:` section, validated as "sim.plant").
template <class V, fields::Of<SimConfig> C>
void visit_fields(V& v, C& c) {
  v.number("integration_rate_hz", c.integration_rate_hz, Range::closed(833.0, 1e6),
           "RK4 substeps per second; >= one per 833 Hz tick: a course-like run at 833 Hz is "
           "within 0.6 mm of 20 kHz (tests/experiment/plant_rate_convergence_test)");
  v.number("actuation_delay_s", c.actuation_delay_s, Range::closed(0.0, 0.03),
           "command -> torque at the shaft: CAN transfer + firmware current loop");
  v.number("wheel_viscous_friction_nm_s_per_rad", c.wheel_viscous_friction_nm_s_per_rad,
           Range::non_negative(), "bearings + gearbox");
  v.number("wheel_coulomb_friction_nm", c.wheel_coulomb_friction_nm, Range::non_negative(),
           "gearbox stiction (smoothed, tanh)");
  v.number("hip_viscous_friction_nm_s_per_rad", c.hip_viscous_friction_nm_s_per_rad,
           Range::non_negative(), "hip bearings + gearbox");
  v.integer("encoder_counts_per_rev", c.encoder_counts_per_rev, 16, 1 << 24,
            "paper: 12-bit encoders");
  v.boolean("encoder_on_rotor", c.encoder_on_rotor,
            "Mini Cheetah: the encoder reads the rotor (resolution divided by the gear ratio)");
  v.number("imu_rate_hz", c.imu_rate_hz, Range::closed(1.0, 2000.0),
           "VN-100 output rate (paper: 200 Hz), sample and hold");
  v.number("imu_pitch_noise_rad", c.imu_pitch_noise_rad, Range::non_negative(), "1 sigma, white");
  v.number("imu_rate_noise_radps", c.imu_rate_noise_radps, Range::non_negative(),
           "1 sigma, white (pitch and yaw rate)");
  v.integer("seed", c.seed, 0, std::numeric_limits<std::int64_t>::max(),
            "IMU noise seed: lock-step runs are reproducible");
  v.number("initial_pitch_rad", c.initial_pitch_rad, Range::closed(-0.5, 0.5),
           "the plant's pitch at start");
  v.number("mass_scale", c.mass_scale, Range::closed(0.5, 2.0),
           "plant body mass / model (mismatch studies)");
  v.number("inertia_scale", c.inertia_scale, Range::closed(0.5, 2.0),
           "plant body inertias / model");
  v.group("ground", "contact of torso and knees with the floor (a fall ends lying down)",
          [&c](auto& g) {
            g.number("body_top_above_hip_m", c.body_top_above_hip_m, Range::closed(0.0, 2.0),
                     "torso top above the hip axis");
            g.number("body_half_depth_m", c.body_half_depth_m, Range::closed(0.0, 1.0),
                     "torso half depth (fore-aft)");
            g.number("stiffness_n_per_m", c.ground_stiffness_n_per_m, Range::closed(1000.0, 1e6),
                     "hard floor: a fall from full height sinks in ~1 cm");
            g.number("damping_n_s_per_m", c.ground_damping_n_s_per_m, Range::closed(0.0, 1e4),
                     "~0.8 of critical for the torso top's contact");
            g.number("friction", c.ground_friction, Range::closed(0.0, 2.0),
                     "Coulomb coefficient, body on floor");
          });
  v.section("mujoco", c.mujoco, "the MuJoCo plant (devices.sim_plant: mujoco in robot.yaml)");
}

}  // namespace satyrr::robot::sim
