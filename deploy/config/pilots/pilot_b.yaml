# Pilot B (paper Sec. VI-C): chose the velocity mapping; fixed gain set with a maximum
# velocity of 1.0 m/s; a moderate first slope and a steeper second one.
pilot: B
mapping: velocity
input_source: torso
calibration:
  theta_h_max_rad: 0.14
  pivot_height_m: 1.0
velocity_mapping:
  p_db_m: 0.01
  alpha_1: 4.0
  p_swp_m: 0.06
  alpha_2: 10.0                # p_max_m is derived: 0.06 + (1.0 - 0.2) / 10 = 0.14 m
  xdot_max_mps: 1.0
yaw_mapping:
  gamma_db_rad: 0.03
  alpha_1: 1.5
  gamma_swp_rad: 0.15
  gamma_max_rad: 0.40
  yaw_rate_max_radps: 1.5
acceleration_mapping:
  theta_db_rad: 0.02
  alpha: 0.2
  derivative_cutoff_hz: 5.0
spring:
  stiffness_px_npm: 500.0
  stiffness_gamma_nmprad: 50.0
  damping_px_nspm: 70.0
  damping_gamma_nmsprad: 5.0
