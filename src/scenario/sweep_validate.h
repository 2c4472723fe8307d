#pragma once
// Checking a sweep before anything runs: every base scenario is read at every point through the
// same path as `--set` (scenario_overrides.h), and a problem that an axis caused (an unknown key,
// a value of the wrong type, a value the semantic checks refuse) is reported at that axis' value
// in the sweep file, not at the `--set` text.

#include <string>
#include <vector>

#include "scenario/diagnostics.h"
#include "scenario/scenario.h"
#include "scenario/sweep_design.h"
#include "scenario/sweep_spec.h"

namespace tacsim {

/// The scenario `file` at `point`: `spec.overrides` then the point's axes applied as `--set`.
/// @throws ScenarioError: a problem of an axis as `sweep.yaml:line:col: key: message (at
///         key=value)`, any other problem of the point as the scenario reports it, followed by
///         "(sweep point N: key=value, ...)".
Scenario LoadSweepPoint(const SweepSpec& spec, const std::string& file, const SweepPoint& point);

}  // namespace tacsim
