#pragma once
// Test-only switches of the `tacsim` binary, set through the environment so no scenario or
// command-line user can hit them by accident.
//
//   TACSIM_TEST_BREAK_ESTIMATOR=theta_sign|k_scale_5pct|phi_offset_2deg|
//                               k_scale_2pct|phi_offset_1deg
//       breaks the estimator on purpose (sim::EstimatorSabotage, applied by the
//       simulation to the estimator's configuration and inputs, never an onboard parameter); ctest
//       -L regression runs the nominal bands with each and requires `tacsim check` to fail.

#include "sim/estimator_sabotage.h"

namespace tacsim::app {

/// The sabotage asked for by TACSIM_TEST_BREAK_ESTIMATOR (kNone when unset). Prints a warning
/// to stderr when set; throws std::invalid_argument on an unknown value.
sim::EstimatorSabotage EstimatorSabotageFromEnvironment();

}  // namespace tacsim::app
