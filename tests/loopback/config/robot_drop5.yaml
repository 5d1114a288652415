# TEST CONFIG: robot_agent over UDPv4 loopback with 5 % of its sent DATA dropped in its own
# transport (link-monitor loss test). Never use this on a robot.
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
  profiles_file: ../../../deploy/dds/satyrr_profiles.xml
  participant_profile: satyrr_loopback_udp
  # Test only: Fast DDS's test_UDPv4Transport drops this share of the DATA this agent sends.
  test_drop_data_percent: 5
  domain_id: 42
link:
  clocks_synchronised: false   # estimate the offset from the echo (it must come out ~0 here)
