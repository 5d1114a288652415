# satyrr_monitor on a robot or HMI computer (installed as /etc/satyrr/monitor.yaml; the unit
# satyrr-monitor.service runs it, not enabled: `systemctl enable --now satyrr-monitor`).
# Read-only: it creates no DDS writer. The participant profile is this computer's (robot:
# satyrr_two_host_robot, HMI: satyrr_two_host_hmi) with its addresses, as in robot.yaml/hmi.yaml.
dds:
  profiles_file: dds/satyrr_profiles.xml
  participant_profile: satyrr_two_host_hmi
  domain_id: 42
  interface_address: 10.10.0.1
  initial_peers: [10.10.0.2]
# DDS Security: the monitor's own identity (satyrr-pki host monitor HOST; export monitor HOST
# /etc/satyrr/security-monitor --owner satyrr): read permissions on every topic, no publish.
security:
  enabled: true
  dir: security-monitor      # relative to this file: /etc/satyrr/security-monitor
  clock_wait_s: 20
http:
  address: 127.0.0.1        # this computer only (ssh -L 8080:127.0.0.1:8080 to look from elsewhere)
  port: 8080
  push_rate_hz: 20
  dygraphs_dir: /usr/share/javascript/dygraphs   # Debian package libjs-dygraphs (a dependency)
