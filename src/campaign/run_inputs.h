#pragma once
// Reading run folders back for `tacsim calibrate`, `replay` and `report`: the resolved scenario,
// log.csv, events.csv and metrics.json, with errors that name the file (exit status 2).

#include <nlohmann/json.hpp>
#include <stdexcept>
#include <string>
#include <vector>

#include "metrics/contact_phase.h"
#include "metrics/run_log.h"
#include "scenario/scenario.h"

namespace tacsim::app {

/// Bad input (missing or malformed file, folder without runs): the command exits with status 2.
class InputError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// A run folder read back.
struct LoadedRun {
  std::string dir;
  Scenario scenario;  ///< scenario.yaml (defaults when the folder has none)
  bool has_scenario_file = false;
  nlohmann::json metrics;  ///< metrics.json (null when not loaded)
  std::vector<metrics::LogRow> rows;
  metrics::PhaseTimes phase;                            ///< from events.csv, else from the log
  std::vector<metrics::ContactTransition> transitions;  ///< likewise
};

/// The run folders under `dir`: `dir` itself when it holds `marker` (e.g. "metrics.json"), else
/// its sub-folders that hold it, sorted by name. Throws InputError naming `dir` when there is
/// none.
std::vector<std::string> FindRunFolders(const std::string& dir, const std::string& marker);

/// The scenario of a run folder (its scenario.yaml, with `overrides`), or the defaults with
/// `overrides` and name `fallback_name` when there is no scenario.yaml. Throws InputError.
Scenario LoadRunScenario(const std::string& dir, const std::vector<std::string>& overrides,
                         const std::string& fallback_name, bool* found = nullptr);

/// Reads metrics.json of `dir`; throws InputError naming the file.
nlohmann::json LoadMetricsJson(const std::string& dir);

/// metrics.json holds the simulation's contact-point truth (`physical_truth`): a tacsim run, not a
/// replay of an external log.
inline bool HasPhysicalTruth(const nlohmann::json& metrics) {
  return metrics.contains("physical_truth") && metrics["physical_truth"].is_object();
}

/// Reads a run folder: scenario, log.csv, events.csv (optional) and, when `with_metrics`,
/// metrics.json. Throws InputError naming the file.
LoadedRun LoadRunFolder(const std::string& dir, bool with_metrics,
                        const std::vector<std::string>& overrides = {});

}  // namespace tacsim::app
