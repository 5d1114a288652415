# HMI hardware: force plate, torso actuators, force-feedback hook, device backends.
# Frame: origin at the centre of the force plate's top surface, x forward, y left, z up.
force_plate:
  surface_height_m: 0.0
  max_condition_number: 1000.0   # of A with moment rows divided by the largest lever arm
  occupied_on_n: 250.0           # "somebody on the plate" above this vertical force ...
  occupied_off_n: 150.0          # ... until it drops below this one (then: stop)
  home_cop_x_m: 0.0
  home_cop_y_m: 0.0
  # Stewart-like: three pairs of inclined uniaxial cells under the plate; axis = direction
  # of the force the cell applies to the plate; f = gain (raw - offset) - tare.
  cells:
    - {position_m: [-0.0855, 0.2349, -0.0500], axis: [-0.8391, 0.1120, 0.5323], gain_n_per_v: 201.3, offset_v: 0.012, tare_n: 18.0}
    - {position_m: [0.0855, 0.2349, -0.0500], axis: [0.8391, 0.1120, 0.5323], gain_n_per_v: 198.7, offset_v: -0.008, tare_n: 17.5}
    - {position_m: [-0.1607, -0.1915, -0.0500], axis: [0.3226, -0.7827, 0.5323], gain_n_per_v: 200.4, offset_v: 0.004, tare_n: 18.2}
    - {position_m: [-0.2462, -0.0434, -0.0500], axis: [-0.5166, 0.6707, 0.5323], gain_n_per_v: 199.1, offset_v: 0.010, tare_n: 17.9}
    - {position_m: [0.2462, -0.0434, -0.0500], axis: [0.5166, 0.6707, 0.5323], gain_n_per_v: 202.0, offset_v: -0.015, tare_n: 18.4}
    - {position_m: [0.1607, -0.1915, -0.0500], axis: [-0.3226, -0.7827, 0.5323], gain_n_per_v: 200.0, offset_v: 0.000, tare_n: 18.1}
torso:
  rest_point_m: [0.0, 0.0, 1.0]  # torso point (harness centre) of the upright operator
  harness_half_width_m: 0.15
  actuators:                     # gimbal centres behind the operator
    - {base_m: [-0.6, 0.25, 1.0], min_length_m: 0.35, max_length_m: 0.90}   # left
    - {base_m: [-0.6, -0.25, 1.0], min_length_m: 0.35, max_length_m: 0.90}  # right
actuators:
  max_force_n: 100.0             # per actuator (paper: 100 N)
  ramp_in_s: 1.0
  ramp_out_s: 0.5
  max_sample_age_ms: 20.0        # older raw sample = HMI device fault (ramp out, stop)
force_feedback:                  # the robot's disturbance on the torso (robot_agent/safety/FORCE_FEEDBACK.md)
  renderer: none                 # none | direct (renders gain * (F_x, M_z)); off unless chosen
  gain: 1.0                      # the paper's "similar force": rendered = gain x estimate
  max_age_ms: 50.0               # older samples ramp the feedback out
  ramp_in_s: 0.3
  ramp_out_s: 0.3
  max_rate_n_per_s: 500.0        # slew limit of the rendered force
  enabled_at_start: true         # operator switch: FIFO "feedback_on" / "feedback_off"
  passivity:                     # the HMI port of the two-port passivity network
    mode: control                # control | observe (no dissipation: tests, tuning)
    tolerance_j: 0.0             # observed energy may go this far below 0 before it acts
    port_rate_hz: 250.0          # PassivityPort published this often
joystick:                        # alternative p_x / gamma_h source (axes -1..1)
  axis_px: 1                     # js axis number for forward lean
  axis_gamma: 0                  # js axis number for twist
  invert_px: true                # stick forward gives negative values on most pads
  invert_gamma: true
backends:
  hmi_device: sim                # sim | iocontroller
  iocontroller:
    remote_host: 127.0.0.1
    remote_port: 47100
    local_port: 47101
    stream_epoch_silence_s: 0.5  # a restarted sequence (controller reboot) is believed after this silence
  sim:
    script: ""                   # pilot script YAML; empty = stand still
    pilot: active                # active | passive (the torso on the spring alone: passivity tests)
    reflex:                      # the simulated pilot's balance reflex (hmi_agent/sim balance_reflex.hpp)
      enabled: false             # leans against unexpected torso forces (the rendered feedback)
      gain_m_per_n: 0.003        # 10 N -> 3 cm lean against it
      latency_s: 0.12            # reflex lag
      max_lean_m: 0.06
  joystick_device: /dev/input/js0
