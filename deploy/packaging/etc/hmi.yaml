# hmi_agent on the HMI computer (installed as /etc/satyrr/hmi.yaml): the force plate and torso
# actuators through the I/O controller (hmi_devices.yaml), the robot computer over UDPv4.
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
  profiles_file: dds/satyrr_profiles.xml
  participant_profile: satyrr_two_host_hmi     # or satyrr_ds_client_hmi (discovery server)
  domain_id: 42
  # This computer's address on the robot network and the robot computer's address.
  interface_address: 10.10.0.1
  initial_peers: [10.10.0.2]
link:
  window_s: 2.0
  clocks_synchronised: false # true only when chrony/PTP keeps the two computers in sync
# DDS Security (Fast DDS builtin plugins): the bundle that satyrr-pki export wrote to
# /etc/satyrr/security (DEPLOYMENT.md, "Provisioning DDS Security"); the file names are the
# bundle's (identity_ca.pem, identity.pem, identity.key, crl.pem, permissions_ca.pem,
# governance.p7s, permissions.p7s). Without it this agent refuses to start (exit 2), as it
# drives real devices over the network; allow_insecure: true (with enabled: false) runs it
# anyway, warned at every start and on the status line.
security:
  enabled: true
  dir: security              # relative to this file: /etc/satyrr/security
  clock_wait_s: 20           # certificates "not yet valid" (clock not set at boot): wait this long, then
                             # exit 1; below the unit's TimeoutStartSec=30s, and systemd restarts it
# Operator input: "devices" (force plate + torso actuators through the pipeline; the
# backend — simulated pilot or the I/O controller — is chosen in the devices file) or
# "scripted" (the velocity profile below, for link tests).
input: devices
devices_file: hmi_devices.yaml
pilot_file: pilots/pilot_b.yaml
operator:
  auto_arm: false            # the operator arms explicitly: echo arm > /run/satyrr/hmi.fifo (true is refused with
                             # a real backend, iocontroller or joystick)
  fifo: /run/satyrr/hmi.fifo # "arm", "estop", "reset", "enable" lines (RuntimeDirectory of the unit)
  arm_pulse_s: 0.2
  link_timeout_s: 0.5        # no RobotState this long: link down (stop, drop force feedback)
  hmi_state_rate_hz: 100
  checkin_period_s: 0.05     # OperatorControl every 50 ms: the robot's e-stop check-in (>= 10 Hz)
# The simulated operator drives to a mark and stops there (simulated pilot only).
goal:
  enabled: false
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
