#pragma once
// Name tables (core/named_values.h) of the estimator's enum-like string parameters
// (estimator_params.yaml names them as its fields' `choices`): the scenario validation, `tacsim
// keys` and the code that interprets the strings read these rows. The docs are those `tacsim keys`
// shows after each name.

#include <array>

#include "core/named_values.h"

namespace tacsim::estimator {

/// `estimator.tilt_source`: the attitude of phi and theta_IMU in eq 1.
enum class TiltSourceMode { kEeImu, kBodyImu };
inline constexpr std::array<NamedValue<TiltSourceMode>, 2> kTiltSources = {{
    {TiltSourceMode::kEeImu, "ee_imu", "paper, the plate IMU; eq 4 always uses it"},
    {TiltSourceMode::kBodyImu, "body_imu", "the flight controller's attitude"},
}};
static_assert(RowsAreIndexed(kTiltSources), "kTiltSources: one row per TiltSourceMode");

/// `estimator.attitude_pairing`: the EE attitude paired with a trackball increment in eqs 3-4.
enum class AttitudePairing { kHeld, kWindowMean };
inline constexpr std::array<NamedValue<AttitudePairing>, 2> kAttitudePairings = {{
    {AttitudePairing::kHeld, "held", "paper, the latest sample: the increment's end; eq 1 always"},
    {AttitudePairing::kWindowMean, "window_mean",
     "the mean since the previous trackball sample: the increment's middle; the held heading "
     "lags the 20 Hz roll, 0.5-0.7 mm/m of drift, docs/results/dual-ball-and-tilt.md"},
}};
static_assert(RowsAreIndexed(kAttitudePairings), "kAttitudePairings: one row per AttitudePairing");

/// `estimator.fusion`: the odometry source.
enum class FusionMode { kNone, kDualBall };
inline constexpr std::array<NamedValue<FusionMode>, 2> kFusionModes = {{
    {FusionMode::kNone, "none", "paper, X19 only"},
    {FusionMode::kDualBall, "dual_ball",
     "X19 and X13 with slip detection, the increment of the ball that did not slip"},
}};
static_assert(RowsAreIndexed(kFusionModes), "kFusionModes: one row per FusionMode");

}  // namespace tacsim::estimator
