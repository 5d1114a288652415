# /etc/satyrr/robot.yaml: robot_agent on the robot computer, real hardware, two hosts.
# Installed by the satyrr package as a conffile (your edits survive upgrades). The simulation
# profile is /etc/satyrr/sim/robot.yaml. Every key is validated at start-up: an unknown key
# or an out-of-range value stops the agent with exit status 2, naming this file and line.
loop:
  rate_hz: 833            # the paper's robot loop (1.2 ms)
  status_rate_hz: 5
realtime:
  sched_fifo_priority: 80 # the unit grants LimitRTPRIO=99
  cpu_affinity: []        # the loop's isolated CPU, e.g. [3] with isolcpus=3 (satyrr_host_check)
  lock_memory: true
  rttime_limit_s: 0.5
dds:
  profiles_file: dds/satyrr_profiles.xml
  participant_profile: satyrr_two_host_robot   # or satyrr_ds_client_robot (discovery server)
  domain_id: 42
  # This computer's address on the robot network and the HMI computer's address.
  interface_address: 10.10.0.2
  initial_peers: [10.10.0.1]
