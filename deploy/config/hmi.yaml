# hmi_agent configuration: loopback on one machine with simulated hardware.
loop:
  rate_hz: 1000           # the paper's HMI loop
  status_rate_hz: 5
realtime:
  sched_fifo_priority: 80
  dds_sched_fifo_priority: 70
  cpu_affinity: []
  lock_memory: true
  rttime_limit_s: 0.5
dds:
  profiles_file: ../dds/satyrr_profiles.xml
  participant_profile: satyrr_loopback
  domain_id: 42
  robot_name: satyrr     # the robot this HMI drives (its dds.robot_name)
link:
  window_s: 2.0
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
# Operator input: "devices" (force plate + torso actuators through the pipeline; the
# backend — simulated pilot or the I/O controller — is chosen in the devices file) or
# "scripted" (the velocity profile below, for link tests).
input: devices
devices_file: hmi_devices.yaml
pilot_file: pilots/pilot_b.yaml
operator:
  auto_arm: true             # the simulated operator arms whenever the robot waits for it
  fifo: ""                   # e.g. /run/satyrr/hmi.fifo: "arm", "estop", "reset", "enable" lines
  arm_pulse_s: 0.2
  link_timeout_s: 0.5        # no RobotState this long: link down (stop, drop force feedback)
  hmi_state_rate_hz: 100
  checkin_period_s: 0.05     # OperatorControl every 50 ms: the robot's e-stop check-in (>= 10 Hz)
# The simulated operator drives to a mark and stops there (simulated pilot only).
goal:
  enabled: true
  distance_m: 4.0
  cruise_speed_mps: 0.8
# Scripted command profile (input: scripted).
script:
  repeat: true
  points:
    - { t_s: 0.0, forward_velocity_mps: 0.0 }
    - { t_s: 2.0, forward_velocity_mps: 0.5 }
    - { t_s: 6.0, forward_velocity_mps: 0.5, yaw_rate_radps: 0.3 }
    - { t_s: 8.0, forward_velocity_mps: 0.0 }
