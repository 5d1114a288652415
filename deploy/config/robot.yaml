# robot_agent configuration: loopback on one machine with the simulated robot (the demo).
# Every key is validated; an unknown key or an out-of-range value stops the agent with
# exit status 2 and a message naming this file, the line and the key.
loop:
  rate_hz: 833            # the paper's robot loop (1.2 ms)
  status_rate_hz: 5       # status line and LinkStats
realtime:
  sched_fifo_priority: 80 # 0 keeps SCHED_OTHER; refused without rights -> warning only
  dds_sched_fifo_priority: 70 # Fast DDS's threads: SCHED_FIFO below the loop (0: SCHED_OTHER)
  cpu_affinity: []        # e.g. [1] for an isolated CPU
  lock_memory: true
  rttime_limit_s: 0.5     # a runaway SCHED_FIFO loop gets SIGXCPU after this CPU time
dds:
  profiles_file: ../dds/satyrr_profiles.xml
  participant_profile: satyrr_loopback
  domain_id: 42
  robot_name: satyrr     # this robot's name: every topic lives under it (rt/satyrr/...)
link:
  window_s: 1.0              # sliding window of the loss and latency figures
  latency_min_samples: 500   # the window's latency p99 counts only over >= 500 samples
  seq_rate_hz: 1100          # a command's seq may advance over the highest by at most
  seq_margin: 200            # seq_margin + seq_rate_hz * (time since it): the 1 kHz HMI + 10 %
  clocks_synchronised: true  # one machine: one clock (two computers: only with chrony/PTP)
# DDS Security (deploy/security/satyrr-pki, DEPLOYMENT.md). Off here: both agents on one
# machine with simulated devices. A two-host profile or a real device backend refuses to
# start without it (exit 2) unless allow_insecure: true (then warned at every start).
security:
  enabled: false
# Record what this agent writes and takes into a bag of its own (README "Recording": rosbag2
# sqlite3 layout, files 0600; fed by the agent's DDS edge through rings, written by a
# SCHED_OTHER thread; the loop only pushes into its ring, no allocation):
# enabled, dir (each start makes dir/<agent>-<UTC time>-<session>), max_file_mb, batch_period_s.
recording:
  enabled: false
# Force feedback (robot_agent/safety/FORCE_FEEDBACK.md): the disturbance observer's estimate of the
# external horizontal force on the body (control.disturbance of the model file) published on
# ForceFeedback, and the robot's port of the two-port passivity network on PassivityPort.
force_feedback:
  enabled: true
  rate_hz: 250               # >= 200 Hz, at most loop.rate_hz (published from the loop thread)
# Robot model, controller gains and the plant simulation (sections model, control, sim).
model_file: robot_model.yaml
devices:
  sim_time: lock_step        # simulated plant: exactly one loop period per step
  sim_plant: analytic        # analytic (RK4, fast) | mujoco (contacts: tyres slip); not with real devices
  local_estop_file: ""       # e.g. /run/satyrr/estop: e-stop asserted while it exists
# Devices. Backends: motors real | sim_can | sim_plant, IMU real | sim_packets | sim_plant.
# The demo runs the plant behind real Mini Cheetah CAN frames (the real motor manager over
# a virtual bus) and real VN-100 binary packets (the real parser): the frame level.
io:
  can:
    interface: can0          # vcan0 with satyrr_sim_motors
    bitrate_bps: 1000000
    master_id: 0             # the firmware's CAN_MASTER: replies arrive on this id
    max_utilisation: 0.9     # 4 motors x 250 bits x 833 Hz = 83 % of 1 Mbit/s (worst-case stuffing)
  motors:
    backend: sim_can
    cycle_rate_hz: 833
    reply_deadline_s: 0.0008 # 4 commands + 4 replies take ~0.8-1.0 ms of bus time
    fault_after_missed: 3    # consecutive cycles without a reply before kMotorFaultNoReply (1..3)
    enable_reply_timeout_s: 0.05
    enable_attempts: 3
    zero_on_enable: false    # set-zero only with the robot held in its zero pose, at standstill
    zero_max_speed_radps: 0.05
    channels:                # robot::Motor order; ranges are the firmware build's.
      # position_max_rad is the build's P_MAX; position_beyond_max how its reply behaves beyond
      # it: wrap (the stock float_to_uint does not clamp, the 16-bit reply wraps) or saturate (a
      # build that clamps: the reply sits at +-P_MAX). The motor manager keeps the position
      # continuous either way (multi-turn tracking, or velocity integration while at the rail),
      # so x_w stays right over any distance; a reply stream the setting cannot produce (stuck
      # at the rail while moving, or a jump across the range) faults the motor as a bad reply.
      # Wheels: a build with P_MAX 95.5 rad (+-15 turns: 5.7 m between wraps); stock: 12.5 rad (0.75 m).
      - {name: hip_left,    can_id: 1, direction: 1,  offset_rad: 0.0,
         ranges: {position_max_rad: 12.5, velocity_max_radps: 65, kp_max_nm_per_rad: 500, kd_max_nm_s_per_rad: 5, torque_max_nm: 18,
                  position_beyond_max: wrap}}
      - {name: hip_right,   can_id: 2, direction: -1, offset_rad: 0.0,
         ranges: {position_max_rad: 12.5, velocity_max_radps: 65, kp_max_nm_per_rad: 500, kd_max_nm_s_per_rad: 5, torque_max_nm: 18,
                  position_beyond_max: wrap}}
      - {name: wheel_left,  can_id: 3, direction: 1,  offset_rad: 0.0,
         ranges: {position_max_rad: 95.5, velocity_max_radps: 65, kp_max_nm_per_rad: 500, kd_max_nm_s_per_rad: 5, torque_max_nm: 18,
                  position_beyond_max: wrap}}
      - {name: wheel_right, can_id: 4, direction: -1, offset_rad: 0.0,
         ranges: {position_max_rad: 95.5, velocity_max_radps: 65, kp_max_nm_per_rad: 500, kd_max_nm_s_per_rad: 5, torque_max_nm: 18,
                  position_beyond_max: wrap}}
  imu:
    backend: sim_packets
    port: /dev/ttyUSB0
    baud: 921600             # a 38-byte packet at 200 Hz needs 76 kbit/s; 921600 keeps latency ~0.4 ms per packet
    stale_after_s: 0.02
    fault_after_s: 0.1
    pitch_sign: 1            # robot pitch (forward lean positive) = sign * VN-100 pitch
    pitch_rate_axis: y
    pitch_rate_sign: 1
    max_angle_rad: 3.141592653589793  # pi; a packet with |yaw|, |pitch| or |roll| beyond is refused (no sample)
    max_rate_radps: 35.0      # per axis; the VN-100 gyro range is 2000 deg/s
    max_accel_mps2: 160.0     # per axis; the VN-100 accelerometer range is 16 g
    frozen_time_after_samples: 4  # this many packets in a row without TimeStartup advancing: refused
    time_offset_window_s: 2.0 # sample age from TimeStartup: host time = TimeStartup + the minimum of
                              # (read time - TimeStartup) over this window (> fault_after_s), so a
                              # late read (stall, burst) keeps the samples' true age
# The virtual CAN bus and VN-100 byte stream of sim_can / sim_packets.
sim_bus:
  latency_s: 0.0001          # one way, per frame
  drop_probability: 0.0
  firmware_timeout_s: 0.05   # the motors' own CAN timeout: zero torque after it (limp)
# Safety supervisor: every transition and threshold is in robot_agent/safety/SAFETY.md.
safety:
  command_stale_s: 0.1          # controlling session's newest command older -> SAFE_STOP
  session_timeout_s: 1.0        # controlling session silent this long -> control released
  degrade_loss_percent: 20      # window loss above -> DEGRADED
  degrade_latency_p99_ms: 40    # window p99 latency above ...
  degrade_latency_hold_s: 1.5   # ... for this long -> DEGRADED (> link.window_s + 0.1 s + a stall)
  recover_loss_percent: 10      # both below (latency when measured) ...
  recover_latency_p99_ms: 25
  recover_hold_s: 1.0           # ... for this long -> TELEOPERATED
  # Speed limits, one per concern (which binds where):
  #   pilot's velocity_mapping.xdot_max_mps (HMI)  the operator's request
  #   command_limits.forward_velocity_mps  absurd value: the command is rejected -> SAFE_STOP
  #   control.reference.top_speed_mps    the robot's top speed (model file): caps xd_des always
  #   degraded_speed_cap_mps             lowers the top speed while DEGRADED (> 0; 0 refused)
  degraded_speed_cap_mps: 0.5   # speed cap when DEGRADED
  safe_stop_decel_mps2: 1.0     # stop profile of SAFE_STOP / BALANCING / DEGRADED's cap approach
  safe_stop_jerk_mps3: 2.0      #   (from 1 m/s: 1.5 s, 0.75 m)
  estop_decel_mps2: 2.0         # stop profile of ESTOPPED's controlled stop
  estop_jerk_mps3: 8.0          #   (from 1 m/s: 0.75 s, 0.375 m)
  estop_max_stop_s: 4.0         # settle then cut: damped after this even if not stopped and lowered
  standstill_speed_mps: 0.05    # |measured speed| below = standing still
  imu_stale_s: 0.05             # IMU sample older -> FAULTED (imu stale)
  torque_limit_hold_s: 0.5      # torque saturation held longer -> FAULTED
  speed_limit_hold_s: 0.5       # motor speed limit held longer -> FAULTED
  fault_clear_hold_s: 1.0       # FAULTED -> IDLE once faults gone this long
  upright_hold_s: 1.0           # FALLEN -> IDLE once upright this long
  operator_checkin_timeout_s: 0.5  # no OperatorControl of the controlling session this long -> SAFE_STOP
  balance_start: automatic      # simulation: IDLE -> BALANCING by itself (real motors: operator_enable only)
  latch_file: estop_latch       # e-stop latch store; relative to this file's folder (or --state-dir)
  latch_store_required: false   # simulation: a missing latch file is unlatched (a real robot: true)
  arm:
    trigger: rising_edge        # rising_edge | hold
    hold_s: 0.5                 # hold: arm_request held this long
    max_forward_velocity_mps: 0.05   # command must be near zero to arm
    max_yaw_rate_radps: 0.1
    max_tilt_rad: 0.02
    max_tilt_rate_radps: 0.2
  command_limits:               # absolute limits: beyond -> SAFE_STOP (command out of range)
    forward_velocity_mps: 2.0
    yaw_rate_radps: 4.0
    tilt_rad: 0.35
    tilt_rate_radps: 5.0
    tilt_accel_radps2: 100.0
