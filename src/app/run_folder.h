#pragma once
// The run folder of design.md: scenario.yaml, model.xml, log.csv, events.csv, metrics.json and
// the TUM trajectories. Every file is written to a temporary name and renamed, and metrics.json
// comes last, so a folder with metrics.json is a complete run and an interrupted one never looks
// complete.

#include <string>

#include "metrics/run_metrics.h"
#include "scenario/scenario.h"
#include "sim/simulation.h"

namespace tacsim::app {

/// Creates `dir` (and parents). Refuses an existing non-empty folder unless `overwrite`.
void PrepareRunFolder(const std::string& dir, bool overwrite);

/// Writes `text` to `path` atomically (temporary file + rename); throws naming the path.
void WriteFileAtomic(const std::string& path, const std::string& text);

/// Scores a finished run (contact phase from t_c to the end of the path).
metrics::RunMetrics ScoreRun(const sim::RunResult& result, const Scenario& scenario);

/// Writes the whole run folder; `wall_time_s` is the run's elapsed real time.
void WriteRunFolder(const std::string& dir, const Scenario& scenario, const std::string& model_xml,
                    const sim::RunResult& result, const metrics::RunMetrics& metrics,
                    double wall_time_s);

}  // namespace tacsim::app
