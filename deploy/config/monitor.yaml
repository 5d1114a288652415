# satyrr_monitor configuration: the live web monitor on the loopback demo (both agents on this
# machine, deploy/config/robot.yaml and hmi.yaml). Read-only: it creates no DDS writer.
dds:
  profiles_file: ../dds/satyrr_profiles.xml
  participant_profile: satyrr_loopback
  domain_id: 42             # the agents' dds.domain_id
# DDS Security: on a secured system give the monitor its own identity
# (deploy/security/satyrr-pki ... monitor: read permissions only, no publish; DEPLOYMENT.md).
security:
  enabled: false
http:
  address: 127.0.0.1        # listen on this host only; 0.0.0.0 exposes the page to the network
  port: 8080
  push_rate_hz: 20          # server-sent events per second per browser
  dygraphs_dir: /usr/share/javascript/dygraphs   # Debian package libjs-dygraphs
