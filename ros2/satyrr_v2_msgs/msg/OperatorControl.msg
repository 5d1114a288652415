# HMI -> robot, reliable and durable (transient local, keep-last 1): what must never be lost
# with a best-effort sample. Published on every change and re-published every
# operator.checkin_period_s (hmi.yaml, default 0.05 s: 20 Hz, at least 10 Hz): the
# controlling session's samples are the robot's e-stop check-in (no sample of it for
# safety.operator_checkin_timeout_s: SAFE_STOP, robot_agent/safety/SAFETY.md).
StreamHeader header
# Latched e-stop of this HMI session: true until the operator resets it.
bool estop
# Incremented by every explicit e-stop reset of the operator (the robot acts on a change).
uint32 estop_reset_count
# The session ends on purpose (clean shutdown): control may pass to another HMI at once.
bool session_ended
# Incremented by every explicit operator "enable" (start balancing). With
# safety.balance_start: operator_enable (every real-motor robot) the robot leaves IDLE for
# BALANCING only on a change within a session (the first sample of a session, a restarted
# HMI's or a durable one, only sets the baseline).
uint32 enable_count
