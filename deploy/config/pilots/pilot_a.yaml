# Pilot A (paper Sec. VI): preferred the acceleration mapping, mapping their maximum
# pitch to a robot tilt of 1.5 deg. Both mappings are kept so the pilot can switch.
pilot: A
mapping: acceleration          # velocity | acceleration
input_source: torso            # torso | force_plate | joystick
calibration:
  theta_h_max_rad: 0.15        # comfortable maximum lean, from `--calibrate`
  pivot_height_m: 1.0          # torso point above the ankle: theta_H = atan2(p_x, h)
velocity_mapping:              # p_x -> wheel velocity
  p_db_m: 0.01
  alpha_1: 5.0                 # (m/s)/m; c_swp = alpha_1 (p_swp - p_db) is derived
  p_swp_m: 0.05
  p_max_m: 0.13                # alpha_2 is derived for continuity at p_max
  xdot_max_mps: 1.4
yaw_mapping:                   # gamma_h -> yaw rate
  gamma_db_rad: 0.03
  alpha_1: 2.0
  gamma_swp_rad: 0.15
  gamma_max_rad: 0.40
  yaw_rate_max_radps: 2.0
acceleration_mapping:          # theta_H -> theta_R^des
  theta_db_rad: 0.02
  theta_r_max_rad: 0.02618     # 1.5 deg; alpha derived from theta_h_max_rad
  derivative_cutoff_hz: 5.0
spring:
  stiffness_px_npm: 400.0
  stiffness_gamma_nmprad: 40.0
  damping_px_nspm: 60.0
  damping_gamma_nmsprad: 4.0
