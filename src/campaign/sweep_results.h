#pragma once
// The results of a sweep folder: sweep.csv (one row per point: the axis values, runs, ok, the
// mission outcomes, mean and std of the scalar metrics and of the track-error percentiles over
// the point's ok runs), sweep.md, and the figure of one metric drawn by scripts/plot_sweep.py.
// Only metrics.json values enter sweep.csv (no wall times), so a merged sweep's file equals the
// unsharded one byte for byte.

#include <ostream>
#include <string>
#include <vector>

#include "campaign/batch_manifest.h"
#include "campaign/run_outcome.h"

namespace tacsim::app {

/// The metric columns of sweep.csv (each as `<name>_mean` and `<name>_std`), plus
/// `completed_pct`: the names `--metric` takes.
const std::vector<std::string>& SweepMetricNames();

/// @throws InputError naming the valid names when `metric` is not one of SweepMetricNames().
void CheckSweepMetric(const std::string& metric);

/// The outcome of every run of `manifest`'s plan that belongs in `dir` (this folder's runs):
/// metrics.json, run_failure.json, or status "missing" when the run has not run (yet).
std::vector<RunOutcome> CollectSweepOutcomes(const std::string& dir, const BatchManifest& manifest);

struct SweepTables {
  std::string csv;
  std::string markdown;
  int points = 0;             ///< rows
  int incomplete_points = 0;  ///< points where a run failed or a mission did not complete
};

/// sweep.csv and sweep.md of `outcomes` (in plan order, this folder's runs), reading each ok
/// run's metrics.json in `dir`. @throws InputError for a malformed metrics.json.
SweepTables BuildSweepTables(const std::string& dir, const BatchManifest& manifest,
                             const std::vector<RunOutcome>& outcomes);

struct SweepWritten {
  SweepTables tables;
  std::string figure;  ///< the PNG, empty when none was drawn
};

/// Writes sweep.csv and sweep.md into `dir`, and with `plots` the figure of `metric` (empty:
/// the sweep's own) into `dir`/plots/sweep_<metric>.png. Warnings (no python, a script that
/// failed) go to `warnings`. @throws InputError for an unknown metric, OutputError when the files
/// cannot be written.
SweepWritten WriteSweepResults(const std::string& dir, const BatchManifest& manifest,
                               const std::vector<RunOutcome>& outcomes, std::string metric,
                               bool plots, std::ostream& warnings);

}  // namespace tacsim::app
