# satyrr_record -c /etc/satyrr/recorder.yaml: the recorder's DDS Security identity
# (satyrr-pki host recorder HOST; export recorder HOST /etc/satyrr/security-recorder):
# subscribe permission on every topic, no publish. Without it a secured domain records nothing.
security:
  enabled: true
  dir: security-recorder     # relative to this file: /etc/satyrr/security-recorder
