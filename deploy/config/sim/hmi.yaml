# /etc/satyrr/sim/hmi.yaml: hmi_agent with simulated operator devices, both agents on one
# computer over DDS loopback (see sim/robot.yaml).
loop:
  rate_hz: 1000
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
script:
  repeat: true
  points:
    - { t_s: 0.0, forward_velocity_mps: 0.0 }
    - { t_s: 2.0, forward_velocity_mps: 0.5 }
    - { t_s: 6.0, forward_velocity_mps: 0.5, yaw_rate_radps: 0.3 }
    - { t_s: 8.0, forward_velocity_mps: 0.0 }
