# satyrr_bag replay -c /etc/satyrr/replay.yaml: the replay's own DDS Security identity
# (satyrr-pki host replay HOST; export replay HOST /etc/satyrr/security-replay): it publishes
# the HMI's topics as an operator session of its own. Replay runs only on a loopback profile,
# into a simulated robot on this computer (never a real backend).
security:
  enabled: true
  dir: security-replay       # relative to this file: /etc/satyrr/security-replay
