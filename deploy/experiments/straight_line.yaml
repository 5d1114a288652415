# Course A of the paper (Sec. IV, Fig. 9): the straight-line speed test. The robot starts at
# the origin heading +x, 4 m before the finish line (paper), after a 3 s countdown (paper).
# Every key is validated (unknown keys and out-of-range values are errors naming the line).
name: straight_line
finish_x_m: 4.0            # paper: started 4 m away from the finish line
countdown_s: 3.0           # paper: 3 s countdown; CT counts from its end
timeout_s: 30.0            # assumed: a run that has not crossed by then failed
settle_after_line_s: 2.0   # paper: "retain stable control ... upon passing of the goal line"; 2 s assumed
region_x_m: [-1.0, 7.0]    # assumed: 1 m behind the start, 3 m of run-out beyond the line
region_y_m: [-1.0, 1.0]    # assumed: a 2 m wide lane (the paper's "predefined region")
cone_radius_m: 0.10        # (no cones here)
footprint_radius_m: 0.15   # half the 0.26 m track + half a wheel's ~4 cm width
unstable_pitch_rad: 0.35   # assumed: 20 deg after the line is losing control
cones: []
