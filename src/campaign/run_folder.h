#pragma once
// The run folder (docs/run-folder.md): scenario.yaml, model.xml, log.csv, events.csv, metrics.json
// and the TUM trajectories. Every file is written to a temporary name and renamed, and metrics.json
// comes last, so a folder with metrics.json is a complete run and an interrupted one never looks
// complete.

#include <stdexcept>
#include <string>

#include "metrics/run_metrics.h"
#include "scenario/scenario.h"
#include "sim/simulation.h"

namespace tacsim::app {

/// Results cannot be written where asked (folder cannot be created or written, disk full): exit
/// status 1 (README), unlike bad input (2). The message names the path and the system's reason.
class OutputError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// Creates `dir` (and parents) and checks that a file can be created in it.
/// @throws OutputError when it cannot be created or written (also before a long run starts);
///         std::runtime_error when it exists and is not empty, unless `overwrite` (bad input).
void PrepareRunFolder(const std::string& dir, bool overwrite);

/// Writes `text` to `path` atomically (temporary file + rename): on any failure `path` is left as
/// it was (absent, or the previous complete file) and the temporary file is removed.
/// @throws OutputError naming the path and the system's reason (e.g. "No space left on device").
void WriteFileAtomic(const std::string& path, const std::string& text);

/// Scores a finished run (contact phase from t_c to the end of the path).
metrics::RunMetrics ScoreRun(const sim::RunResult& result, const Scenario& scenario);

/// Writes the whole run folder; `wall_time_s` is the run's elapsed real time.
void WriteRunFolder(const std::string& dir, const Scenario& scenario, const std::string& model_xml,
                    const sim::RunResult& result, const metrics::RunMetrics& metrics,
                    double wall_time_s);

}  // namespace tacsim::app
