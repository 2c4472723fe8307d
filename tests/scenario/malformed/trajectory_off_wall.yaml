# expected error: 6:15: mission.trajectory.length_m: the line path leaves the wall
name: trajectory_off_wall
mission:
  trajectory:
    type: line
    length_m: 10
