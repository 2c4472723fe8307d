#include "faults/slip_calibration.h"

#include <algorithm>
#include <cmath>

namespace tacsim::faults {
namespace {

// Measured in the closed loop (faults_integration_tests FaultFlight.DISABLED_SlipCalibrationSweep,
// run with --gtest_also_run_disabled_tests): the default mission flying a 0.6 m line at 0.1 m/s on
// the 0 deg wall (d setpoint -3 mm, distance PID on, wall friction 0.8, normal force ~1.5-3 N),
// the sensing ball's friction and damping set for a 4 s window inside FOLLOW (0.38 m of true
// travel); severity = 1 - odometry travel / true TCP travel in the wall plane over the window.
// The nominal run loses 0.3 % in the same window (the first row). Friction is held at 0.05 and the
// damping swept: once c * omega exceeds mu N r the ball slides and turns only as fast as mu N r
// drives it against the damping. The last row is mu = 0 (pure sliding, measured 1.000). Because
// the damping torque grows with the rolling speed, the table holds for trajectory speeds near
// 0.1 m/s; faster paths slip more, slower ones less.
constexpr SlipSetting kTable[] = {
    {0.000, 0.05, 1.0e-6},  // measured 0.003 (= nominal)
    {0.007, 0.05, 1.0e-5}, {0.079, 0.05, 2.0e-5}, {0.260, 0.05, 3.0e-5}, {0.491, 0.05, 5.0e-5},
    {0.611, 0.05, 7.0e-5}, {0.720, 0.05, 1.0e-4}, {0.806, 0.05, 1.5e-4}, {0.851, 0.05, 2.0e-4},
    {0.895, 0.05, 3.0e-4}, {0.935, 0.05, 5.0e-4}, {0.966, 0.05, 1.0e-3}, {1.000, 0.00, 1.0e-3},
};

}  // namespace

const SlipSetting* SlipCalibrationTable(int* rows) {
  *rows = static_cast<int>(sizeof(kTable) / sizeof(kTable[0]));
  return kTable;
}

SlipSetting SlipSettingForSeverity(double severity) {
  constexpr int kRows = static_cast<int>(sizeof(kTable) / sizeof(kTable[0]));
  const double s = std::clamp(severity, 0.0, 1.0);
  int upper = 1;
  while (upper < kRows - 1 && kTable[upper].severity < s) ++upper;
  const SlipSetting& a = kTable[upper - 1];
  const SlipSetting& b = kTable[upper];
  const double w = std::clamp((s - a.severity) / (b.severity - a.severity), 0.0, 1.0);
  SlipSetting out;
  out.severity = s;
  out.friction = a.friction + w * (b.friction - a.friction);
  out.damping_nmspr = std::exp(std::log(a.damping_nmspr) +
                               w * (std::log(b.damping_nmspr) - std::log(a.damping_nmspr)));
  return out;
}

}  // namespace tacsim::faults
