# hmi_agent configuration: loopback on one machine with simulated hardware.
loop:
  rate_hz: 1000           # the paper's HMI loop
  status_rate_hz: 5
realtime:
  sched_fifo_priority: 80
  cpu_affinity: []
  lock_memory: true
  rttime_limit_s: 0.5
dds:
  profiles_file: ../dds/satyrr_profiles.xml
  participant_profile: satyrr_loopback
  domain_id: 42
# Scripted command profile (used until the operator devices drive the HMI).
script:
  repeat: true
  points:
    - { t_s: 0.0, forward_velocity_mps: 0.0 }
    - { t_s: 2.0, forward_velocity_mps: 0.5 }
    - { t_s: 6.0, forward_velocity_mps: 0.5, yaw_rate_radps: 0.3 }
    - { t_s: 8.0, forward_velocity_mps: 0.0 }
