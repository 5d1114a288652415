# robot_agent configuration: loopback on one machine with simulated hardware.
# Every key is validated; an unknown key or an out-of-range value stops the agent with
# exit status 2 and a message naming this file, the line and the key.
loop:
  rate_hz: 833            # the paper's robot loop (1.2 ms)
  status_rate_hz: 5       # status line and LinkStats
realtime:
  sched_fifo_priority: 80 # 0 keeps SCHED_OTHER; refused without rights -> warning only
  cpu_affinity: []        # e.g. [1] for an isolated CPU
  lock_memory: true
  rttime_limit_s: 0.5     # a runaway SCHED_FIFO loop gets SIGXCPU after this CPU time
dds:
  profiles_file: ../dds/satyrr_profiles.xml
  participant_profile: satyrr_loopback
  domain_id: 42
