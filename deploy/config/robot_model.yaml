# SATYRR physical model, balance control and plant simulation.
# Sections: model (read by parse_robot_model), control (parse_control_config),
# sim (parse_sim_config). Unknown keys are errors. Units are in the key names.
# Sign convention: x forward, pitch theta positive when the body leans toward +x.

model:
  gravity_mps2: 9.81
  # Paper: robot weighs 6.8 kg in total. Assumed split: 2 x 0.35 kg wheels (hub, tyre,
  # half the motor housing), 6.1 kg carried by the axles (torso, battery, legs, motors).
  body_mass_kg: 6.1
  wheel_mass_kg: 0.35
  # Assumed: torso+legs about its CoM, ~ m (0.25 m height)^2 / 3.
  body_pitch_inertia_kgm2: 0.12
  # Assumed: torso ~0.25 m x 0.15 m slab about the vertical axis.
  body_yaw_inertia_kgm2: 0.06
  # Assumed: one wheel about its axle: 0.35 kg disc (6e-4) + Mini Cheetah rotor reflected
  # through 6:1 (~9e-4).
  wheel_inertia_kgm2: 1.5e-3
  # Assumed 0.06 m: 30 rad/s x 0.06 m = 1.8 m/s, so the paper's 1.4 m/s top speed keeps a
  # 22 % margin (the paper: "its wheel size and maximum motor speed" limit it to 1.4 m/s).
  wheel_radius_m: 0.06
  # Assumed track width r_c between wheel contact points.
  wheel_separation_m: 0.26
  # Assumed: equal links of 0.14 m (fully extended hip-to-wheel 0.28 m).
  leg_link_length_m: 0.14
  # Assumed: one leg (links, pulley, reflected hip rotor) about the hip axis.
  leg_inertia_kgm2: 0.01
  # Assumed: body CoM 0.08 m above the hip axis; with h = 0.22 m, L = 0.30 m.
  com_above_hip_m: 0.08
  # Paper: nominal hip height 0.28 m above ground = h + wheel radius -> h = 0.22 m.
  nominal_height_m: 0.22
  # Paper: Mini Cheetah actuators, 24 N m peak, 30 rad/s, 6:1.
  motor_peak_torque_nm: 24.0
  motor_max_speed_radps: 30.0
  # Assumed: full torque up to 20 rad/s, linearly derated to 0 at 30 rad/s (back-EMF on 24 V).
  motor_torque_knee_radps: 20.0
  gear_ratio: 6.0
  # Physics: the wheel torque reacts on the body. false = eq. (1) exactly as printed.
  wheel_torque_reacts_on_body: true

control:
  # Paper: controller at 833 Hz (the DARE uses this period, ZOH).
  loop_rate_hz: 833
  lqr:
    # dare: K from Q, R below for this model; fixed: K below as given.
    gain_source: dare
    # Tuned in simulation so a 1.0 m/s step settles within 5 % in < 2 s with the wheel
    # torque well inside 24 N m (see tests/control/balance_sim_test.cpp).
    q_diag: [400.0, 100.0, 400.0, 1.0]   # on [x_w - x_des (m), theta (rad), xd_w (m/s), thetad (rad/s)]
    r: 0.02                              # on u, the wheel force (N)
    # Paper: K = [-180, -640, -120, -70] (T_s 1 ms, u = -K q); accepted with gain_source: fixed.
    k: [-180.0, -640.0, -120.0, -70.0]
  height:
    height_des_m: 0.22          # = model.nominal_height_m
    kp_nm_per_rad: 100.0        # paper
    kd_nm_s_per_rad: 1.0        # paper
    # E-stop settle height: the robot lowers to this before its motors are damped, so it
    # topples from low (onto its knees, see sim.ground). The balance gain is scheduled over
    # [min_height_m, height_des_m] (DARE per height, each checked stable).
    min_height_m: 0.10          # assumed: hip at 1.20 rad, 0.1 rad off the folded stop
    max_rate_mps: 0.15          # assumed: the height reference slews no faster (0.8 s down)
  yaw:
    kp_nm_per_rad: 1.0          # paper
    kd_nm_s_per_rad: 0.1        # paper
    max_error_rad: 0.5          # assumed: yaw reference never runs further ahead (no wind-up)
  reference:
    top_speed_mps: 1.4          # paper's top speed; must stay <= 0.9 x 30 rad/s x r
    # Velocity-mode slew. The jerk limit sets the lean rate thd = (1 + kappa) jerk / g, and
    # the wheel overshoots the CoM by ~(J / m_o L) thd while the body un-leans: with 8 m/s^3
    # a 1.0 m/s step peaked at 1.54 m/s (wheel), with 2 m/s^3 at 1.02 m/s (settled 1.7 s).
    accel_limit_mps2: 1.2       # assumed: keeps the lean below ~9 deg (1.5 reached 10.9 deg)
    jerk_limit_mps3: 2.0        # tuned in simulation, see above
    # First-order lag on xdd_des: the lean rate (1 + kappa) jerk / g then never steps (a step
    # asks the wheels for an impulse: a 2 m/s^3 stop's wheel speed jumped 0.2 m/s, an
    # 8 m/s^3 e-stop's 0.5 m/s); delays a stop by about this.
    lean_smoothing_s: 0.03
    max_position_error_m: 0.25  # assumed: x_des is dragged along beyond this (no wind-up)
    stop_max_position_error_m: 0.05  # stop mode: at most 5 cm of roll-back after a stop
    max_yaw_rate_radps: 2.0     # assumed
    yaw_accel_limit_radps2: 6.0 # assumed
    max_tilt_rad: 0.087         # assumed: 5 deg; the paper's pilot used 1.5 deg at most
    tilt_rate_limit_radps: 0.5  # assumed: tilt commands slew no faster than this
  limits:
    wheel_torque_nm: 24.0       # paper: actuator peak
    hip_torque_nm: 24.0         # paper: actuator peak
    speed_limit_radps: 30.0     # paper: actuator top speed
  estimator:
    imu_max_age_s: 0.05         # VN-100 at 200 Hz: 5 ms nominal, 10 missed samples = stale
    extrapolate_pitch: true     # theta += thetad * sample age
  fall:
    pitch_limit_rad: 0.6        # assumed: ~35 deg is not recoverable with 24 N m
    damping_kd_nm_s_per_rad: 0.5
  disturbance:                  # external horizontal force on the body (force feedback, FORCE_FEEDBACK.md)
    enabled: true
    bandwidth_hz: 10.0          # momentum observer's low pass: 90 % of a step in 37 ms (issue 19: 100 ms)
    output_filter_hz: 20.0      # low pass on the estimate against the IMU rate noise (0: none)
    max_force_n: 200.0          # estimate clamped here

sim:
  # The plant uses the model section above; these are the simulation's own settings.
  integration_rate_hz: 20000        # RK4 substeps (>= 833 Hz: the experiment harness uses 833, by convergence); 25 per 833 Hz tick
  actuation_delay_s: 0.0005         # assumed: CAN transfer + firmware current loop
  wheel_viscous_friction_nm_s_per_rad: 0.005  # assumed: bearings + gearbox
  wheel_coulomb_friction_nm: 0.03   # assumed: gearbox stiction (smoothed, tanh)
  hip_viscous_friction_nm_s_per_rad: 0.05     # assumed
  encoder_counts_per_rev: 4096      # paper: 12-bit encoders
  encoder_on_rotor: true            # Mini Cheetah: the encoder reads the rotor (before 6:1)
  imu_rate_hz: 200                  # paper: VN-100 at 200 Hz, sample and hold
  imu_pitch_noise_rad: 0.001        # assumed: ~0.06 deg, 1 sigma
  imu_rate_noise_radps: 0.005       # assumed: 1 sigma
  seed: 1                           # IMU noise seed: lock-step runs are reproducible
  initial_pitch_rad: 0.0
  mass_scale: 1.0                   # plant body mass / model (mismatch studies)
  inertia_scale: 1.0                # plant body inertias / model
  ground:                           # contact of torso and knees with the floor (a fall ends lying down)
    body_top_above_hip_m: 0.25      # assumed: torso (battery, computer) 0.25 m above the hip axis
    body_half_depth_m: 0.08         # assumed: torso 0.16 m deep fore-aft
    stiffness_n_per_m: 500000       # assumed: hard floor; a fall from full height sinks in ~1 cm
    damping_n_s_per_m: 2000         # ~0.8 of critical for the ~3 kg the torso top weighs at its contact
    friction: 0.6                   # assumed: plastic on floor
  mujoco:                           # the MuJoCo plant (robot.yaml devices.sim_plant: mujoco)
    timestep_s: 0.0005              # MuJoCo step: within 0.3 mm of 0.25 ms over a 4 m drive (tests/sim_mujoco)
    tyre_friction: 0.9              # assumed: rubber tyre on a hard floor (slides beyond it)
    contact_time_constant_s: 0.004  # contact softness (MuJoCo solref), >= 2 timesteps
    contact_damping_ratio: 1.0
    torso_half_width_m: 0.10        # assumed: torso box half width across the track
