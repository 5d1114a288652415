# /etc/satyrr/hmi.yaml: hmi_agent on the HMI (operator) computer, real hardware, two hosts.
# Installed by the satyrr package as a conffile (your edits survive upgrades). The simulation
# profile is /etc/satyrr/sim/hmi.yaml. Every key is validated at start-up.
loop:
  rate_hz: 1000           # the paper's HMI loop
  status_rate_hz: 5
realtime:
  sched_fifo_priority: 80
  cpu_affinity: []        # the loop's isolated CPU, e.g. [3] with isolcpus=3
  lock_memory: true
  rttime_limit_s: 0.5
dds:
  profiles_file: dds/satyrr_profiles.xml
  participant_profile: satyrr_two_host_hmi     # or satyrr_ds_client_hmi (discovery server)
  domain_id: 42
  # This computer's address on the robot network and the robot computer's address.
  interface_address: 10.10.0.1
  initial_peers: [10.10.0.2]
# Scripted command profile: stands still until the operator devices drive the HMI.
script:
  repeat: true
  points:
    - { t_s: 0.0, forward_velocity_mps: 0.0 }
