# Robot -> HMI, 833 Hz, best effort, keep-last 1.

# safety_state: the robot supervisor's state (robot_agent/safety/SAFETY.md).
uint32 SAFETY_STATE_IDLE=0
uint32 SAFETY_STATE_BALANCING=1
uint32 SAFETY_STATE_TELEOPERATED=2
uint32 SAFETY_STATE_DEGRADED=3
uint32 SAFETY_STATE_SAFE_STOP=4
uint32 SAFETY_STATE_FALLEN=5
uint32 SAFETY_STATE_FAULTED=6
uint32 SAFETY_STATE_ESTOPPED=7

# safety_reason: the reason of the supervisor's last transition and its command status.
# The values are the wire contract (robot_agent/safety SafetyReason, tied by static_asserts):
# new reasons are appended, never renumbered.
uint32 SAFETY_REASON_NONE=0
uint32 SAFETY_REASON_STARTUP=1
uint32 SAFETY_REASON_CONTROLLER_READY=2
uint32 SAFETY_REASON_CONTROLLER_LOST=3
uint32 SAFETY_REASON_ARMED=4
uint32 SAFETY_REASON_COMMAND_STALE=5
uint32 SAFETY_REASON_COMMAND_NON_FINITE=6
uint32 SAFETY_REASON_COMMAND_OUT_OF_RANGE=7
uint32 SAFETY_REASON_SESSION_ENDED=8
uint32 SAFETY_REASON_SESSION_TIMED_OUT=9
uint32 SAFETY_REASON_FOREIGN_SESSION=10
uint32 SAFETY_REASON_LINK_LOSS_HIGH=11
uint32 SAFETY_REASON_LATENCY_HIGH=12
uint32 SAFETY_REASON_LINK_RECOVERED=13
uint32 SAFETY_REASON_ESTOP_HMI=14
uint32 SAFETY_REASON_ESTOP_LOCAL=15
uint32 SAFETY_REASON_ESTOP_RESTORED=16
uint32 SAFETY_REASON_LATCH_STORE_CORRUPT=17
uint32 SAFETY_REASON_ESTOP_RESET=18
uint32 SAFETY_REASON_FALL_DETECTED=19
uint32 SAFETY_REASON_FALL_CLEARED=20
uint32 SAFETY_REASON_MOTOR_SILENT=21
uint32 SAFETY_REASON_IMU_STALE=22
uint32 SAFETY_REASON_CAN_BUS_OFF=23
uint32 SAFETY_REASON_TORQUE_LIMIT_HELD=24
uint32 SAFETY_REASON_SPEED_LIMIT_HELD=25
uint32 SAFETY_REASON_FAULT_CLEARED=26
uint32 SAFETY_REASON_NO_COMMAND=27
uint32 SAFETY_REASON_NOT_ARMED=28
uint32 SAFETY_REASON_NO_COMPATIBLE_HMI=29
uint32 SAFETY_REASON_OPERATOR_CHECKIN_LOST=30
uint32 SAFETY_REASON_LATCH_STORE_MISSING=31
uint32 SAFETY_REASON_LATCH_SAVE_FAILED=32
uint32 SAFETY_REASON_UNCLEAN_EXIT=33
uint32 SAFETY_REASON_OPERATOR_ENABLE=34
uint32 SAFETY_REASON_NOT_ENABLED=35

# device_fault_flags: one layout, the parts never overlap (robot_agent/safety static_asserts
# its constants against these; satyrr::msg_names::device_fault_names decodes it):
#   bits  0..7   the safety supervisor's own judgements: IMU stale, CAN bus-off, torque limit
#                held, speed limit held, fallen (5..7 reserved)
#   bits  8..23  motor i (robot order: 0 hip_left, 1 hip_right, 2 wheel_left, 3 wheel_right)
#                in bits 8 + 4 i .. 11 + 4 i: its fault code (DEVICE_FAULT_MOTOR_* within the
#                nibble; no reply = the motor is silent)
#   bits 24..27  the CAN bus: DEVICE_FAULT_BUS_* (bit 27 reserved)
#   bits 28..31  the IMU device's own status: DEVICE_FAULT_IMU_DEVICE_* (30..31 reserved)
# Decimal values: rosidl accepts no shift expressions.
uint32 DEVICE_FAULT_IMU_STALE=1
uint32 DEVICE_FAULT_CAN_BUS_OFF=2
uint32 DEVICE_FAULT_TORQUE_LIMIT_HELD=4
uint32 DEVICE_FAULT_SPEED_LIMIT_HELD=8
uint32 DEVICE_FAULT_FALLEN=16
uint32 DEVICE_FAULT_SUPERVISOR_MASK=255
uint32 DEVICE_FAULT_MOTOR_SHIFT=8
uint32 DEVICE_FAULT_MOTOR_CODE_BITS=4
uint32 DEVICE_FAULT_MOTOR_NO_REPLY=1
uint32 DEVICE_FAULT_MOTOR_NOT_ENABLED=2
uint32 DEVICE_FAULT_MOTOR_BAD_REPLY=4
uint32 DEVICE_FAULT_BUS_SHIFT=24
uint32 DEVICE_FAULT_BUS_ERROR_PASSIVE=1
uint32 DEVICE_FAULT_BUS_OFF=2
uint32 DEVICE_FAULT_BUS_TX_FAILED=4
uint32 DEVICE_FAULT_IMU_SHIFT=28
uint32 DEVICE_FAULT_IMU_DEVICE_DEGRADED=1
uint32 DEVICE_FAULT_IMU_DEVICE_FAULT=2

StreamHeader header
CommandEcho echo
# Commands of echo.session_id that arrived at the robot (unique sequence numbers, counted in
# the DDS listener at arrival), and the first and highest sequence number seen:
# (highest - first + 1) commands were sent while the link was up.
uint32 cmd_received_count
uint32 cmd_first_seq
uint32 cmd_highest_seq
uint32 safety_state                # SAFETY_STATE_*
uint32 safety_reason               # SAFETY_REASON_*
bool motors_damped                 # the supervisor's motor mode: damped (never limp)
uint64 controller_session_id       # the HMI session in control (0: none)
uint32 rejected_foreign_commands   # commands of other sessions rejected (total)
# Balance state, filled by the balance controller; invalid until it runs.
bool balance_valid
float64 pitch_rad
float64 pitch_rate_radps
float64 position_m
float64 velocity_mps
float64 yaw_rad
float64 yaw_rate_radps
float64 height_m
float64 velocity_des_mps
float64[2] wheel_torque_nm
float64[2] hip_torque_nm
uint32 device_fault_flags          # DEVICE_FAULT_* above
uint32 loop_overruns
# Control authority without DDS Security (robot_agent/safety SAFETY.md, "Control
# authority"), totals since start:
uint32 rejected_foreign_writer     # commands of a controlling/adopted session from another DataWriter
uint32 rejected_implausible_seq    # commands whose seq jump the stream's rate cannot explain
uint32 rejected_operator_control   # OperatorControl acts refused (a forged end or reset)
uint32 rejected_link_stats         # LinkStats not from the controlling session's participant
# The robot's limits, for the HMI to map into (wire v2): its reference's top speed
# (control.reference.top_speed_mps) and yaw-rate cap (control.reference.max_yaw_rate_radps).
float64 top_speed_mps
float64 max_yaw_rate_radps
