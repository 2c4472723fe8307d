# Yaw error against the spread of the revolute joint's rest angle on the ground (zeroed into the
# encoder at take-off, so a constant theta offset per flight): how large a spread explains the
# paper's 4.6 deg yaw-error std? 4 flights per point; the error bars are the flight-to-flight
# spread of the mean yaw error. Set 2's line without its fault windows.
#   tacsim sweep scenarios/sweeps/hinge_rest.yaml -j 2 [--metric coverage_pct]
name: hinge_rest
base: ../paper/set2_line_0deg.yaml
trials: 4
set: {faults: []}
metric: yaw_error_mean_deg
axes:
  randomize.hinge_rest_deg: {from: 0, to: 4, steps: 5}
