# The robot agent's `safety:` section (paste into deploy/config/robot.yaml). Every key is
# optional; the values shown are the defaults, justified in robot_agent/safety/config/src/safety_config_yaml.cpp
# and listed per transition in robot_agent/safety/SAFETY.md.
safety:
  command_stale_s: 0.1          # controlling session's newest command older -> SAFE_STOP
  session_timeout_s: 1.0        # controlling session silent this long -> control released
  degrade_loss_percent: 20      # window loss above -> DEGRADED
  degrade_latency_p99_ms: 40    # window p99 latency (link section: window_s, latency_min_samples) above ...
  degrade_latency_hold_s: 2.5   # ... for this long -> DEGRADED; must exceed link.window_s +
                                # link.publish_period_s + the longest stall to ride out (0.1 s)
  recover_loss_percent: 10      # both below (latency when measured) ...
  recover_latency_p99_ms: 25
  recover_hold_s: 1.0           # ... for this long -> TELEOPERATED
  # Speed limits, one per concern (which binds where):
  #   pilot's velocity_mapping.xdot_max_mps (HMI)  the operator's request
  #   command_limits.forward_velocity_mps  absurd value: the command is rejected -> SAFE_STOP
  #   control.reference.top_speed_mps    the robot's top speed (model file): caps xd_des always
  #   degraded_speed_cap_mps             lowers the top speed while DEGRADED (> 0; 0 refused)
  degraded_speed_cap_mps: 0.5   # speed cap when DEGRADED
  safe_stop_decel_mps2: 1.0     # stop profile of SAFE_STOP / BALANCING / DEGRADED's cap approach
  safe_stop_jerk_mps3: 2.0      #   (from 1 m/s: 1.5 s, 0.75 m)
  estop_decel_mps2: 2.0         # stop profile of ESTOPPED's controlled stop
  estop_jerk_mps3: 8.0          #   (from 1 m/s: 0.75 s, 0.375 m)
  estop_max_stop_s: 4.0         # settle then cut: damped after this even if not stopped and lowered
  standstill_speed_mps: 0.05    # |measured speed| below = standing still
  imu_stale_s: 0.05             # IMU sample older -> FAULTED (imu stale)
  torque_limit_hold_s: 0.5      # torque saturation held longer -> FAULTED
  speed_limit_hold_s: 0.5       # motor speed limit held longer -> FAULTED
  fault_clear_hold_s: 1.0       # FAULTED -> IDLE once faults gone this long
  upright_hold_s: 1.0           # FALLEN -> IDLE once upright this long
  operator_checkin_timeout_s: 0.5  # no OperatorControl of the controlling session this long -> SAFE_STOP
  balance_start: operator_enable  # IDLE -> BALANCING only on the operator's "enable"; automatic: by itself
                                  # (simulation only: refused with io.motors.backend: real)
  latch_file: estop_latch       # e-stop latch store; relative to this file's folder
  latch_store_required: true    # missing/corrupt latch file = latched; a failed save refuses arming
  arm:
    trigger: rising_edge        # rising_edge | hold
    hold_s: 0.5                 # hold: arm_request held this long
    max_forward_velocity_mps: 0.05   # command must be near zero to arm
    max_yaw_rate_radps: 0.1
    max_tilt_rad: 0.02
    max_tilt_rate_radps: 0.2
  command_limits:               # absolute limits: beyond -> SAFE_STOP (command out of range)
    forward_velocity_mps: 2.0
    yaw_rate_radps: 4.0
    tilt_rad: 0.35
    tilt_rate_radps: 5.0
    tilt_accel_radps2: 100.0
