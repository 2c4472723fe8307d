# expected error: 4:15: wall.position_m: the take-off point (0, 0) is 0.5 m from the wall plane (wall.position_m (0, 0.5), wall.yaw_deg 0); it must be on the UAV's side with at least 0.8 m clearance
name: wall_at_start
wall:
  position_m: [0.0, 0.5]
