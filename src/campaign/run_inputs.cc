#include "campaign/run_inputs.h"

#include <algorithm>
#include <filesystem>
#include <fstream>

#include "scenario/scenario_io.h"

namespace tacsim::app {
namespace fs = std::filesystem;

std::vector<std::string> FindRunFolders(const std::string& dir, const std::string& marker) {
  std::error_code error;
  if (!fs::is_directory(dir, error)) throw InputError(dir + ": not a folder");
  if (fs::exists(fs::path(dir) / marker, error)) return {dir};
  std::vector<std::string> runs;
  for (const fs::directory_entry& entry : fs::directory_iterator(dir, error)) {
    if (entry.is_directory(error) && fs::exists(entry.path() / marker, error)) {
      runs.push_back(entry.path().string());
    }
  }
  if (error) throw InputError(dir + ": cannot list: " + error.message());
  std::sort(runs.begin(), runs.end());
  if (runs.empty()) {
    throw InputError(dir + ": no run folder (neither " + marker + " in it nor in a sub-folder)");
  }
  return runs;
}

Scenario LoadRunScenario(const std::string& dir, const std::vector<std::string>& overrides,
                         const std::string& fallback_name, bool* found) {
  const fs::path path = fs::path(dir) / "scenario.yaml";
  std::error_code error;
  const bool exists = fs::exists(path, error);
  if (found != nullptr) *found = exists;
  try {
    if (exists) return LoadScenarioFile(path.string(), overrides);
    return LoadScenarioString("name: " + fallback_name + "\n", "<defaults>", overrides);
  } catch (const std::exception& e) {
    throw InputError(e.what());
  }
}

nlohmann::json LoadMetricsJson(const std::string& dir) {
  const std::string path = (fs::path(dir) / "metrics.json").string();
  std::ifstream in(path);
  if (!in) throw InputError(path + ": cannot open");
  try {
    nlohmann::json j = nlohmann::json::parse(in);
    if (!j.is_object()) throw InputError(path + ": not a JSON object");
    return j;
  } catch (const nlohmann::json::exception& e) {
    throw InputError(path + ": malformed JSON: " + e.what());
  }
}

LoadedRun LoadRunFolder(const std::string& dir, bool with_metrics,
                        const std::vector<std::string>& overrides) {
  LoadedRun run;
  run.dir = dir;
  run.scenario =
      LoadRunScenario(dir, overrides, fs::path(dir).filename().string(), &run.has_scenario_file);
  if (with_metrics) run.metrics = LoadMetricsJson(dir);
  const std::string log_path = (fs::path(dir) / "log.csv").string();
  try {
    run.rows = metrics::ReadLogCsv(log_path);
  } catch (const std::exception& e) {
    throw InputError(e.what());
  }
  const fs::path events_path = fs::path(dir) / "events.csv";
  std::error_code error;
  if (fs::exists(events_path, error)) {
    std::vector<metrics::EventRecord> events;
    try {
      events = metrics::ReadEventsCsv(events_path.string());
    } catch (const std::exception& e) {
      throw InputError(e.what());
    }
    run.phase = metrics::PhaseTimesFromEvents(events);
    run.transitions = metrics::TransitionsFromEvents(events);
  } else {
    run.phase = metrics::PhaseTimesFromLog(run.rows);
    run.transitions = metrics::TransitionsFromLog(run.rows);
  }
  return run;
}

}  // namespace tacsim::app
