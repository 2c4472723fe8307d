#pragma once
// The one rulebook of the estimator's parameters (`estimator:` in a scenario): the scenario
// validation reports every broken rule at its file position, the TactileOdometry constructor
// refuses the first.

#include "core/param_rules.h"
#include "estimator/estimator_params.h"

namespace tacsim::estimator {

/// Every rule of `params` (keys relative to `estimator:`, e.g. "k_scale", "inertial.hold_s").
void CheckRules(const EstimatorParams& params, RuleCheck* rules);

}  // namespace tacsim::estimator
