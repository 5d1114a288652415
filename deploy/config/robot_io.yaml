# Robot hardware I/O (parsed by satyrr::robot_io::parse_robot_io_config).
can:
  interface: can0          # vcan0 with satyrr_sim_motors
  bitrate_bps: 1000000
  master_id: 0             # the firmware's CAN_MASTER: replies arrive on this id
  max_utilisation: 0.9     # 4 motors x 250 bits x 833 Hz = 83 % of 1 Mbit/s (worst-case stuffing)
motors:
  # real: SocketCAN on can.interface | sim_can: simulated Mini Cheetah firmware answering
  # real frames on the in-process virtual bus (satyrr::robot_sim_io) | sim_plant: the plant
  # simulation directly, no frames (sim: former name of sim_plant)
  backend: real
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
    # Classic ranges shown (P_MAX 12.5 rad: 0.75 m of wheel travel between wraps).
    - {name: hip_left,    can_id: 1, direction: 1,  offset_rad: 0.0,
       ranges: {position_max_rad: 12.5, velocity_max_radps: 65, kp_max_nm_per_rad: 500, kd_max_nm_s_per_rad: 5, torque_max_nm: 18,
                position_beyond_max: wrap}}
    - {name: hip_right,   can_id: 2, direction: -1, offset_rad: 0.0,
       ranges: {position_max_rad: 12.5, velocity_max_radps: 65, kp_max_nm_per_rad: 500, kd_max_nm_s_per_rad: 5, torque_max_nm: 18,
                position_beyond_max: wrap}}
    - {name: wheel_left,  can_id: 3, direction: 1,  offset_rad: 0.0,
       ranges: {position_max_rad: 12.5, velocity_max_radps: 65, kp_max_nm_per_rad: 500, kd_max_nm_s_per_rad: 5, torque_max_nm: 18,
                position_beyond_max: wrap}}
    - {name: wheel_right, can_id: 4, direction: -1, offset_rad: 0.0,
       ranges: {position_max_rad: 12.5, velocity_max_radps: 65, kp_max_nm_per_rad: 500, kd_max_nm_s_per_rad: 5, torque_max_nm: 18,
                position_beyond_max: wrap}}
imu:
  # real: VN-100 on the serial port | sim_packets: simulated VN-100 binary packets through
  # the same parser (satyrr::robot_sim_io) | sim_plant: the plant simulation directly (or sim)
  backend: real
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
