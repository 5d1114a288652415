# HMI -> anyone (logs, operator displays), ~100 Hz, best effort: what the HMI measured and
# rendered. Frames: force plate x forward, y left, z up.

# stop_reason: why the HMI commands a stop.
uint32 HMI_STOP_NONE=0
uint32 HMI_STOP_NOBODY_ON_PLATE=1
uint32 HMI_STOP_DEVICE_FAULT=2
uint32 HMI_STOP_KINEMATICS_FAULT=3
uint32 HMI_STOP_JOYSTICK_DISCONNECTED=4
uint32 HMI_STOP_LINK_DOWN=5

StreamHeader header
float64[3] force_n
float64[3] moment_nm
bool cop_valid
float64 cop_x_m
float64 cop_y_m
bool nobody_on_plate
float64 torso_px_m
float64 torso_gamma_rad
float64 p_x_input_m                # the p_x the mapping used (torso, CoP or joystick)
float64 theta_h_rad
float64 sensitivity_mps_per_rad
float64[2] actuator_force_n        # commanded (spring + force feedback), |f| <= 100 N
float64 spring_ramp                # 0..1
float64 feedback_ramp              # 0..1
uint32 stop_reason                 # HMI_STOP_*
bool link_up                       # RobotState newer than operator.link_timeout_s
bool estop
