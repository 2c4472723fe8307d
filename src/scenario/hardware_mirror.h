#pragma once
// Onboard constants that mirror the hardware: the estimator's trackball resolution and ball
// diameter (`estimator.counts_per_rev`, `estimator.ball_diameter_m`) follow the simulated
// sensor's (`sensors.trackball.*`) unless the scenario sets them, so changing the sensor does
// not silently rescale the odometry. An explicit value that differs is kept (a deliberate
// mis-calibration) and reported as a warning.

#include <vector>

#include "scenario/diagnostics.h"
#include "scenario/scenario.h"

namespace tacsim {

/// Copies each sensor value into its estimator key when `found` has no location for that key
/// (and the sensor value is valid); returns one warning per explicit key whose value differs
/// from the sensor's, located at the estimator key.
std::vector<Diagnostic> MirrorHardwareConstants(Scenario* scenario, const KeyLocations& found);

}  // namespace tacsim
