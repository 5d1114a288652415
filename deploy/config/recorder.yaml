# satyrr_record --config: its DDS Security identity (the `security:` section the agents have).
# On a secured domain the recorder needs its own identity, role "recorder" of
# deploy/security/satyrr-pki (subscribe permission on every topic, no publish):
#   satyrr-pki host recorder HOST && satyrr-pki export recorder HOST DIR
# then security.enabled: true and security.dir: DIR (relative paths: to this file's folder).
# Without it, a secured domain records nothing (Fast DDS matches no writer).
security:
  enabled: false
  dir: security-recorder
