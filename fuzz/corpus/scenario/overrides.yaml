# seed for fuzz_scenario: "#set" lines are passed as --set overrides
#set wall.yaw_deg=15
#set mission.trajectory.length_m=0.8
#set faults[0].type=slip
#set faults[0].severity=0.3
#set sensors.trackball.rate_hz=25
name: overrides
mission:
  trajectory: {type: sine, amplitude_m: 0.1}
