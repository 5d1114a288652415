# HMI -> robot, 1 kHz, best effort, keep-last 1: the operator's command.

# mode: what the robot integrates.
uint32 COMMAND_MODE_STOP=0
uint32 COMMAND_MODE_VELOCITY=1
uint32 COMMAND_MODE_ACCELERATION=2

# source: the HMI's input device.
uint32 INPUT_SOURCE_SCRIPTED=0
uint32 INPUT_SOURCE_TORSO=1
uint32 INPUT_SOURCE_FORCE_PLATE=2
uint32 INPUT_SOURCE_JOYSTICK=3

StreamHeader header
uint32 mode
uint32 source
# Velocity mode (paper eq. piecewise_map): desired wheel velocity and yaw rate.
float64 forward_velocity_mps
float64 yaw_rate_radps
# Acceleration mode (paper eq. piecewise_acc_map): desired robot tilt and its first and
# second time derivatives, differentiated on the HMI; the robot integrates accEqn.
float64 tilt_des_rad
float64 tilt_des_rate_radps
float64 tilt_des_accel_radps2
# Operator intent flags.
bool arm_request
# The HMI's operator check-in count: advanced by the HMI's supervising thread (the one that
# publishes OperatorControl) at each check-in period while it is alive, copied into every
# command by the loop. It never advances when only the command sender runs, so a stuck
# supervisor still stops the robot (robot_agent/safety/SAFETY.md, operator check-in).
uint32 operator_checkin_count
