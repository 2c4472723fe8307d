#pragma once
// The one rulebook of the sensors' parameters (`sensors:` in a scenario): the scenario validation
// reports every broken rule at its file position, each sensor's constructor refuses the first.
// The rates of the tick-clock sensors need the physics rate and stay with their clocks
// (MakeSensorRate, and the scenario's own rate check).

#include "core/param_rules.h"
#include "sensors/sensor_params.h"

namespace tacsim::sensors {

void CheckRules(const TrackballParams& params, RuleCheck* rules);
void CheckRules(const ImuParams& params, RuleCheck* rules);
void CheckRules(const MocapParams& params, RuleCheck* rules);
/// Every sensor's rules, keys under their section ("trackball.counts_per_rev", ...).
void CheckRules(const SensorParams& params, RuleCheck* rules);

}  // namespace tacsim::sensors
