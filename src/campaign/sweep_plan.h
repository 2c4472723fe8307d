#pragma once
// The run list of `tacsim sweep`: points x base scenario files x trials, as a batch plan the
// batch runner executes. Every point flies the same seeds (common random numbers: two points
// differ by their axis values, not by their draws). Run folders are `p<NNN>-<name>-seed<N>`.

#include <string>
#include <vector>

#include "campaign/batch_manifest.h"
#include "scenario/sweep_design.h"
#include "scenario/sweep_spec.h"

namespace tacsim::app {

struct SweepPlan {
  BatchPlan plan;
  SweepManifest manifest;
  std::vector<SweepPoint> points;
};

/// Expands `spec` and reads every base scenario at every point before anything runs.
/// @throws ScenarioError with every problem (`sweep.yaml:line:col: key: message` for an axis),
///         std::invalid_argument for a missing base or two runs with the same folder name.
SweepPlan MakeSweepPlan(const SweepSpec& spec);

}  // namespace tacsim::app
