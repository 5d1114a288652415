# Course B of the paper (Sec. IV, Fig. 9A): the 3-cone agility drill, driven as a weave. The
# paper shows the layout only in a photograph, without dimensions; ASSUMED here: three cones
# on the start-finish centreline at 1, 2 and 3 m (the 4 m split evenly: the photograph shows
# three cones evenly spaced between the start and the goal line), passed left, right, left
# ("going through the cones in a weave-like pattern"). With these the path lengths (paper:
# 5.03 m joystick, 5.18 m HMI) are predictions, not fits.
name: three_cone_weave
finish_x_m: 4.0
countdown_s: 3.0
timeout_s: 30.0
settle_after_line_s: 2.0
region_x_m: [-1.0, 7.0]
region_y_m: [-1.0, 1.0]    # assumed: a 2 m wide lane
cone_radius_m: 0.10        # assumed: a small training cone's base, 0.2 m across
footprint_radius_m: 0.15   # half the 0.26 m track + half a wheel's ~4 cm width
unstable_pitch_rad: 0.35
cones:
  - {x_m: 1.0, y_m: 0.0, pass: left}
  - {x_m: 2.0, y_m: 0.0, pass: right}
  - {x_m: 3.0, y_m: 0.0, pass: left}
