# The experiment harness (satyrr_experiment, experiment/): the agents' own configuration
# files, the plant's integration rate, the link model and the pilot models. Every key is
# validated. Sources: "paper" (the SATYRR telelocomotion paper), "assumed", or "fitted: <to
# which paper number>" (only the fitted ones may be compared with the paper as agreement).
robot_config: ../config/robot.yaml        # sim_can + sim_packets: the frame-level robot
hmi_config: ../config/hmi.yaml
pilot_a_profile: ../config/pilots/pilot_a.yaml  # pilot A's mapping gains (paper: 1.5 deg tilt max)
pilot_b_profile: ../config/pilots/pilot_b.yaml  # pilot B: velocity mapping, 1.0 m/s fixed gains
course_straight: straight_line.yaml
course_cone: three_cone_weave.yaml
# RK4 rate of the plant: chosen by convergence (tests/experiment/plant_rate_convergence_test
# prints the table): the lowest candidate whose 10 s course-like run stays within 1 mm of the
# 20 kHz reference (833 Hz: 0.55 mm; 1666 Hz: 0.10 mm; 10 kHz: 0.02 mm) and whose push-over
# comes to rest at the same pitch. 833 Hz is one RK4 step per robot tick (plus the splits at
# the IMU's 200 Hz samples). The agents keep robot_model.yaml's 20 kHz.
plant_integration_rate_hz: 833
transport:                # assumed: the lab's WiFi hop between HMI and robot computers
  delay_s: 0.002
  jitter_s: 0.001
  loss_probability: 0.0
# The paper-matching standing oscillation profile (+-0.075 m, "a combination of actuation
# delay and friction in the wheels"): see the report's fidelity notes for what it gives.
paper_oscillation:
  actuation_delay_s: 0.012
  wheel_coulomb_friction_nm: 0.3
pilots:
  pilot_a_hmi:            # pilot A on the HMI (leaning and twisting)
    perception_delay_s: 0.20   # assumed: FPV goggles ~30 ms + visuomotor reaction ~170 ms
    pose_noise_m: 0.01         # assumed
    yaw_noise_rad: 0.01        # assumed
    prediction_s: 0.35         # assumed: anticipates its own delay + lag (0.2 + 0.15 s)
    start_delay_s: 0.2         # assumed: a predictable countdown, no visual reaction needed
    speed_gain_per_s: 1.5      # assumed: acceleration mapping, accel asked per m/s of speed error
    max_lean_m: 0.13           # pilot_a.yaml: p_max_m (the calibrated comfortable lean)
    max_twist_rad: 0.40        # pilot_a.yaml: gamma_max_rad
    lean_noise_m: 0.002        # assumed: postural sway input (low-passed by the body)
    twist_noise_rad: 0.005     # assumed
    reaction_lag_s: 0.15       # hmi_sim default: neuromuscular lag
    lean_bandwidth_hz: 1.2     # hmi_sim default: postural loop bandwidth
    twist_bandwidth_hz: 1.5    # hmi_sim default
    hand_lag_s: 0.05           # (joystick only)
    variability: 0.1           # assumed: +-10 % run to run (delay, turn speed, cruise, gate offset), start +-0.1 s
    planner:
      cruise_speed_mps: 1.4    # paper: the pilot throttled maximum input on the straight line
      lateral_accel_mps2: 0.4  # FITTED: pilot A's turn speed, one value for both devices (see pilot_a_joystick)
      lookahead_m: 0.6         # assumed
      preview_m: 1.0           # assumed
      gate_offset_m: 0.45      # assumed: aims 0.45 m beside a cone's centre (0.2 m clear of contact)
      gate_half_length_m: 0.2  # assumed: ... along a 0.4 m straight beside it
      run_out_m: 2.0
  pilot_a_joystick:       # pilot A's thumb on the joystick: same planner, faster hand
    perception_delay_s: 0.20
    pose_noise_m: 0.01
    yaw_noise_rad: 0.01
    prediction_s: 0.25         # assumed: delay + thumb lag
    start_delay_s: 0.2         # assumed: as on the HMI
    speed_gain_per_s: 1.5
    max_lean_m: 1.0            # full stick deflection (units of the stick: -1..1)
    max_twist_rad: 1.0
    lean_noise_m: 0.01         # assumed: stick deflection noise
    twist_noise_rad: 0.01
    reaction_lag_s: 0.15       # (HMI body only: the joystick pilot stands still)
    lean_bandwidth_hz: 1.2
    twist_bandwidth_hz: 1.5
    hand_lag_s: 0.05           # assumed: thumb ~3 Hz
    variability: 0.1
    planner:
      cruise_speed_mps: 1.4
      lateral_accel_mps2: 0.4  # FITTED (with pilot_a_hmi's): the paper's best 3-cone joystick CT, 9.2 s
      lookahead_m: 0.6
      preview_m: 1.0
      gate_offset_m: 0.45
      gate_half_length_m: 0.2
      run_out_m: 2.0
  pilot_b_hmi:            # pilot B on the HMI (velocity mapping, paper Sec. V-C)
    perception_delay_s: 0.20
    pose_noise_m: 0.01
    yaw_noise_rad: 0.01
    prediction_s: 0.35
    start_delay_s: 0.2         # assumed
    speed_gain_per_s: 1.5
    max_lean_m: 0.14           # pilot_b.yaml: derived p_max_m
    max_twist_rad: 0.40
    lean_noise_m: 0.002
    twist_noise_rad: 0.005
    reaction_lag_s: 0.15
    lean_bandwidth_hz: 1.2
    twist_bandwidth_hz: 1.5
    hand_lag_s: 0.05
    variability: 0.1
    planner:
      cruise_speed_mps: 1.4
      lateral_accel_mps2: 0.4  # assumed: as pilot A (fitted there)
      lookahead_m: 0.6
      preview_m: 1.0
      gate_offset_m: 0.45
      gate_half_length_m: 0.2
      run_out_m: 2.0
