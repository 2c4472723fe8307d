#pragma once
// Slip severity -> run-time (friction, ball damping) of the sensing ball. The friction threshold
// of the ball is sharp (mujoco notes 5), so graded slip is made with a low sliding friction plus
// viscous ball-joint damping: once the damping torque at the rolling speed exceeds mu N r the ball
// slides and turns only as fast as mu N r can drive it against the damping.

namespace tacsim::faults {

/// One row of the calibration table.
struct SlipSetting {
  double severity = 0.0;       ///< share of the surface travel the ball does not see
  double friction = 0.0;       ///< ball sliding friction
  double damping_nmspr = 0.0;  ///< ball-joint damping [N m s/rad]
};

/// The measured table (rows by increasing severity), see slip_calibration.cc for how it was made.
const SlipSetting* SlipCalibrationTable(int* rows);

/// Interpolates the table at `severity` (clamped to [0, 1]): linear in the friction and in the
/// logarithm of the damping between the two rows around it.
SlipSetting SlipSettingForSeverity(double severity);

}  // namespace tacsim::faults
