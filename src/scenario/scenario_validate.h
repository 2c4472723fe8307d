#pragma once
// Semantic checks of a scenario: rates (positive, dividing the physics rate), ranges, enum-like
// strings, expect bands, and the world setup (take-off clearance from the wall, the trajectory
// staying on the wall).

#include <vector>

#include "scenario/diagnostics.h"
#include "scenario/scenario.h"

namespace tacsim {

/// Least horizontal distance [m] between the take-off point and the wall plane.
constexpr double kMinStartClearance_m = 0.8;

/// Largest |wall.yaw_deg| [deg] (the wall must face the UAV's side).
constexpr double kMaxWallYaw_deg = 89.0;

/// Every semantic problem of `scenario`. Each is attributed to a key path and, when `locations`
/// holds where that key was read (file:line:col or a `--set` override), to that location; else
/// to `locations.file()` without a position. Sensor and controller rates must divide the physics
/// rate (core/time.h PeriodTicks); sensors.mocap.rate_hz is exempt (an asynchronous stream, see
/// core/time.h AsyncRate).
std::vector<Diagnostic> ValidateScenario(const Scenario& scenario,
                                         const KeyLocations& locations = KeyLocations());

}  // namespace tacsim
