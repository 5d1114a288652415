# satyrr_bag replay --config: its DDS Security identity (the `security:` section the agents
# have). Under DDS Security the replay runs as an operator session of its own identity, role
# "replay" of deploy/security/satyrr-pki (publishes the HMI's topics, reads the robot's; the
# robot judges it like any HMI: authority, check-in and arming rules unchanged):
#   satyrr-pki host replay HOST && satyrr-pki export replay HOST DIR
# then security.enabled: true and security.dir: DIR (relative paths: to this file's folder).
security:
  enabled: false
  dir: security-replay
