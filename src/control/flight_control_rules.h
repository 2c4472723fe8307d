#pragma once
// The rulebook of the flight controller's parameters (their struct:
// control/flight_control_params.h, generated from flight_control_params.yaml), implemented in
// flight_control_rules.cc.

#include "control/flight_control_params.h"
#include "core/param_rules.h"

namespace tacsim::control {

/// The one rulebook of the flight controller's parameters (keys relative to `flight_control:`;
/// the loop rates need the physics rate and are checked with the tick clock): the scenario
/// validation reports every broken rule, FlightController refuses the first.
void CheckRules(const FlightControlParams& params, RuleCheck* rules);

}  // namespace tacsim::control
