#include "campaign/batch_plan.h"

#include <algorithm>
#include <filesystem>
#include <set>
#include <stdexcept>

#include "scenario/envelope.h"
#include "scenario/scenario_io.h"

namespace tacsim::app {
namespace fs = std::filesystem;

std::vector<std::string> ScenarioFilesOf(const std::string& input) {
  std::error_code error;
  if (fs::is_regular_file(input, error)) return {fs::absolute(input).lexically_normal().string()};
  if (!fs::is_directory(input, error)) {
    throw std::invalid_argument(input + ": no such scenario file or folder");
  }
  std::vector<std::string> files;
  for (const fs::directory_entry& entry : fs::directory_iterator(input, error)) {
    if (entry.is_regular_file(error) && entry.path().extension() == ".yaml") {
      files.push_back(fs::absolute(entry.path()).lexically_normal().string());
    }
  }
  if (error) throw std::invalid_argument(input + ": cannot list: " + error.message());
  if (files.empty()) throw std::invalid_argument(input + ": folder holds no *.yaml scenario");
  std::sort(files.begin(), files.end());
  return files;
}

BatchPlan MakeBatchPlan(const BatchRequest& request) {
  if (request.inputs.empty()) throw std::invalid_argument("no scenario file or folder given");
  if (request.trials && *request.trials < 1) {
    throw std::invalid_argument("--trials must be at least 1");
  }
  BatchPlan plan;
  for (const std::string& input : request.inputs) {
    for (const std::string& file : ScenarioFilesOf(input)) {
      // the same file twice (e.g. a folder and one of its files) is flown once
      if (std::find(plan.scenario_files.begin(), plan.scenario_files.end(), file) ==
          plan.scenario_files.end()) {
        plan.scenario_files.push_back(file);
      }
    }
  }
  // read and validate every scenario before anything runs
  std::vector<ScenarioError> errors;
  std::set<std::string> dirs;
  for (const std::string& file : plan.scenario_files) {
    Scenario scenario;
    try {
      scenario = LoadScenarioFile(file, request.overrides);
    } catch (const ScenarioError& e) {
      errors.push_back(e);
      continue;
    }
    for (const std::string& warning : EnvelopeWarnings(scenario)) {
      plan.warnings.push_back(file + ": " + warning);
    }
    if (const std::string warning = DurationWarning(scenario); !warning.empty()) {
      plan.warnings.push_back(file + ": " + warning);
    }
    const int trials = request.trials.value_or(scenario.trials);
    if (trials < 1) throw std::invalid_argument(file + ": trials must be at least 1");
    const int64_t first_seed = request.seed_base.value_or(scenario.seed);
    for (int i = 0; i < trials; ++i) {
      PlannedRun run;
      run.index = static_cast<int>(plan.runs.size());
      run.scenario_file = file;
      run.name = scenario.name;
      run.seed = first_seed + i;
      run.dir = run.name + "-seed" + std::to_string(run.seed);
      if (!dirs.insert(run.dir).second) {
        throw std::invalid_argument(file + ": run folder " + run.dir +
                                    " twice in the batch (two scenarios with the same name?)");
      }
      plan.runs.push_back(std::move(run));
    }
  }
  if (!errors.empty()) {
    std::vector<Diagnostic> all;
    for (const ScenarioError& e : errors) {
      all.insert(all.end(), e.diagnostics().begin(), e.diagnostics().end());
    }
    throw ScenarioError(std::move(all));
  }
  return plan;
}

Shard ParseShard(const std::string& text) {
  const size_t slash = text.find('/');
  Shard shard;
  try {
    if (slash == std::string::npos) throw std::invalid_argument("");
    size_t used_k = 0, used_n = 0;
    shard.k = std::stoi(text.substr(0, slash), &used_k);
    shard.n = std::stoi(text.substr(slash + 1), &used_n);
    if (used_k != slash || used_n != text.size() - slash - 1) throw std::invalid_argument("");
  } catch (const std::exception&) {
    throw std::invalid_argument("--shard " + text + ": expected K/N, e.g. 2/4");
  }
  if (shard.n < 1 || shard.k < 1 || shard.k > shard.n) {
    throw std::invalid_argument("--shard " + text + ": need 1 <= K <= N");
  }
  return shard;
}

std::vector<PlannedRun> ShardRuns(const BatchPlan& plan, const Shard& shard) {
  std::vector<PlannedRun> runs;
  for (const PlannedRun& run : plan.runs) {
    if (run.index % shard.n + 1 == shard.k) runs.push_back(run);
  }
  return runs;
}

}  // namespace tacsim::app
