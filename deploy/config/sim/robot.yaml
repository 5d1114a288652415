# /etc/satyrr/sim/robot.yaml: robot_agent with simulated hardware, both agents on one
# computer over DDS loopback. Installed beside the hardware defaults; paths are relative to
# this file's folder in the installed layout (/etc/satyrr/sim -> /etc/satyrr/dds).
#   robot_agent -c /etc/satyrr/sim/robot.yaml & hmi_agent -c /etc/satyrr/sim/hmi.yaml
loop:
  rate_hz: 833
  status_rate_hz: 5
realtime:
  sched_fifo_priority: 80 # refused without rights -> warning only
  cpu_affinity: []
  lock_memory: true
  rttime_limit_s: 0.5
dds:
  profiles_file: ../dds/satyrr_profiles.xml
  participant_profile: satyrr_loopback
  domain_id: 42
