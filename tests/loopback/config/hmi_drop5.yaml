# TEST CONFIG: 5 % of the DATA this agent sends is dropped in its own transport
# (link-monitor loss test). Never use this on a robot.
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
  profiles_file: ../../../deploy/dds/satyrr_profiles.xml
  participant_profile: satyrr_loopback_udp
  # Test only: Fast DDS's test_UDPv4Transport drops this share of the DATA this agent sends.
  test_drop_data_percent: 5
  domain_id: 42
# Scripted command profile (used until the operator devices drive the HMI).
script:
  repeat: true
  points:
    - { t_s: 0.0, forward_velocity_mps: 0.0 }
    - { t_s: 2.0, forward_velocity_mps: 0.5 }
    - { t_s: 6.0, forward_velocity_mps: 0.5, yaw_rate_radps: 0.3 }
    - { t_s: 8.0, forward_velocity_mps: 0.0 }
link:
  clocks_synchronised: false   # estimate the offset from the echo (it must come out ~0 here)
input: scripted   # the scripted velocity profile below (a link test needs no pilot)
