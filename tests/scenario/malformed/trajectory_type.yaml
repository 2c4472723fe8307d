# expected error: 5:11: mission.trajectory.type: unknown trajectory type 'spiral'; valid values: line, sine, circle, rectangle
name: trajectory_type
mission:
  trajectory:
    type: spiral
