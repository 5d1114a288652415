# TEST CONFIG: hmi_agent as the "hmi" host of the network-fault suite (tests/fault):
# its own network namespace, UDPv4 only over a veth pair (10.77.0.1 here, the robot at
# 10.77.0.2). Both namespaces share one clock. The harness passes --domain-id per scenario.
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
  participant_profile: satyrr_two_host_hmi
  interface_address: 10.77.0.1
  initial_peers: [10.77.0.2]
  domain_id: 42
# Two network namespaces without certificates: DDS Security off, said explicitly.
security:
  allow_insecure: true
# A steady command: the robot must track it through every fault that is meant to be ridden out.
# The scripted operator: its profile runs while the robot is driven (from the arm on).
input: scripted
script:
  repeat: false
  points:
    - { t_s: 0.0, forward_velocity_mps: 0.0 }
    - { t_s: 1.0, forward_velocity_mps: 0.3 }
link:
  clocks_synchronised: true   # two namespaces, one kernel clock
