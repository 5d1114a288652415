# TEST CONFIG: robot_agent as the "robot" host of the network-fault suite (tests/fault):
# its own network namespace, UDPv4 only over a veth pair (10.77.0.2 here, the HMI at
# 10.77.0.1). Both namespaces share one clock, so the link monitor takes one-way latency
# straight from the stamps. The harness passes --domain-id per scenario.
loop:
  rate_hz: 833            # the paper's robot loop (1.2 ms)
  status_rate_hz: 5
realtime:
  sched_fifo_priority: 80
  cpu_affinity: []
  lock_memory: true
  rttime_limit_s: 0.5
dds:
  profiles_file: ../../../deploy/dds/satyrr_profiles.xml
  participant_profile: satyrr_two_host_robot
  interface_address: 10.77.0.2
  initial_peers: [10.77.0.1]
  domain_id: 42
link:
  clocks_synchronised: true   # two namespaces, one kernel clock
