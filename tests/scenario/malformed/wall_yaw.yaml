# expected error: 3:17: wall.yaw_deg: must be in [-89, 89], got 90
name: wall_yaw
wall: {yaw_deg: 90}
