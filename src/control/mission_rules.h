#pragma once
// The rulebooks of the mission's parameters (their struct: control/mission_params.h, generated
// from mission_params.yaml), implemented in mission_rules.cc.

#include <string>

#include "control/mission_params.h"
#include "core/param_rules.h"

namespace tacsim::control {

/// The one rulebook of a trajectory section (keys relative to `mission.trajectory:`); the
/// scenario validation reports every broken rule, WallTrajectory refuses the first.
void CheckRules(const TrajectoryParams& params, RuleCheck* rules);
/// The same for a mission section, its trajectory under "trajectory." (keys relative to
/// `mission:`); Mission refuses the first broken rule. `stroke_m` > 0: the end effector's
/// stroke, which bounds d_setpoint_m from below as well (the scenario knows it, the mission on
/// its own does not: there the rule is d <= 0).
void CheckRules(const MissionParams& params, RuleCheck* rules, double stroke_m = 0.0);

/// "" when valid, else "mission.trajectory.KEY: what is wrong" (the first broken rule).
std::string CheckTrajectoryParams(const TrajectoryParams& params);

/// "" when valid, else "mission.KEY: what is wrong" for the first broken rule.
std::string CheckMissionParams(const MissionParams& params);

}  // namespace tacsim::control
