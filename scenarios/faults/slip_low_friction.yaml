# Slip without a fault: on a slippery wall mu N r is below the ball bearing's friction torque, so
# the ball slides by itself (at mu = 0.02 with the default press and bearing model the odometry
# reads 0.52 m of the 0.60 m path, 13 % short; 0.41 m with ball_bearing_model: per_dof). Compare
# the on-track error with the nominal run.
name: fault_slip_low_friction
seed: 1
duration_s: 60
wall:
  friction: 0.02
mission:
  trajectory: {type: line, speed_mps: 0.1, length_m: 0.6}
# regression bands: slip without a fault (nominal friction 0.8: on-track ~0 %, 0.6 m of odometry)
# measured 14.5 % and 0.52 m
expect:
  on_track_pct@0.5.p50: {min: 10}
  path_length_odom_m: {max: 0.55}
