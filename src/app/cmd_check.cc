// tacsim check RUN_DIR|BATCH_DIR ...
// Evaluates every run's `expect:` bands (its resolved scenario.yaml) on its metrics.json and
// lists each failed band with the measured value. Exit 0 all pass, 1 a band failed or a run did
// not finish ok, 2 bad input (no run folder, unreadable files).
#include <cmath>
#include <iomanip>
#include <iostream>
#include <sstream>

#include "app/commands.h"
#include "app/run_inputs.h"
#include "metrics/expect_check.h"

namespace tacsim::app {
namespace {

struct CheckOptions {
  std::vector<std::string> dirs;
  bool verbose = false;
  bool allow_no_bands = false;
};

struct RunVerdict {
  int bands = 0;
  int failed = 0;
};

std::string Value(double value) {
  if (std::isnan(value)) return "n/a";
  std::ostringstream s;
  s << std::setprecision(6) << value;
  return s.str();
}

RunVerdict CheckRun(const std::string& dir, const CheckOptions& options) {
  const Scenario scenario = LoadRunScenario(dir, {}, "", nullptr);
  const nlohmann::json metrics = LoadMetricsJson(dir);
  RunVerdict verdict;
  std::vector<std::string> lines;
  const std::string status = metrics.value("status", std::string("?"));
  if (status != "ok") {
    ++verdict.bands;
    ++verdict.failed;
    const nlohmann::json failure = metrics.value("failure", nlohmann::json());
    lines.push_back("  FAIL status = " + status +
                    (failure.is_string() ? " (" + failure.get<std::string>() + ")" : ""));
  }
  std::vector<metrics::BandCheck> checks;
  // a mission that did not complete fails unless the scenario expects that very outcome
  if (scenario.expect.count(metrics::kMissionOutcomeMetric) == 0) {
    if (std::optional<metrics::BandCheck> outcome = metrics::CheckMissionOutcome(metrics)) {
      checks.push_back(*outcome);
    }
  }
  for (const auto& [metric, band] : scenario.expect) {
    const metrics::ExpectBounds bounds{band.min, band.max, band.band, band.min_length_m};
    for (const metrics::BandCheck& check :
         metrics::CheckExpectBand(metric, bounds, metrics, band.equals)) {
      checks.push_back(check);
    }
  }
  for (const metrics::BandCheck& check : checks) {
    ++verdict.bands;
    if (!check.pass) ++verdict.failed;
    if (check.pass && !options.verbose) continue;
    const bool outcome = check.metric == metrics::kMissionOutcomeMetric;
    std::string line = std::string(check.pass ? "  ok   " : "  FAIL ") + check.metric + " = " +
                       (outcome && !check.note.empty() ? check.note : Value(check.value));
    if (!check.bound.empty()) line += ", want " + check.bound;
    if (!outcome && !check.note.empty()) line += " (" + check.note + ")";
    lines.push_back(line);
  }
  std::cout << dir << ": " << verdict.bands << " bands, " << verdict.failed << " failed";
  if (scenario.expect.empty()) std::cout << " (the scenario has no expect: bands)";
  std::cout << "\n";
  for (const std::string& line : lines) std::cout << line << "\n";
  return verdict;
}

int Check(const CheckOptions& options) {
  std::vector<std::string> runs;
  try {
    for (const std::string& dir : options.dirs) {
      for (const std::string& run : FindRunFolders(dir, "metrics.json")) runs.push_back(run);
    }
  } catch (const std::exception& e) {
    std::cerr << "tacsim check: " << e.what() << "\n";
    return 2;
  }
  int failed_runs = 0, without_bands = 0, bands = 0;
  for (const std::string& run : runs) {
    try {
      const RunVerdict verdict = CheckRun(run, options);
      bands += verdict.bands;
      if (verdict.failed > 0) ++failed_runs;
      if (verdict.bands == 0) ++without_bands;
    } catch (const std::exception& e) {
      std::cerr << "tacsim check: " << e.what() << "\n";
      return 2;
    }
  }
  std::cout << "tacsim check: " << runs.size() << " runs, " << bands << " bands, " << failed_runs
            << " runs failed\n";
  if (failed_runs > 0) return 1;
  if (bands == 0 && !options.allow_no_bands) {
    // a check of nothing must not look like a pass
    std::cerr << "tacsim check: no run has expect: bands (use --allow-no-bands to accept)\n";
    return 1;
  }
  return 0;
}

}  // namespace

void RegisterCheckCommand(CLI::App* app) {
  auto options = std::make_shared<CheckOptions>();
  CLI::App* cmd = app->add_subcommand(
      "check", "evaluate the scenarios' expect: bands on run or batch folders (exit 1 on a miss)");
  cmd->add_option("runs", options->dirs, "run folders or batch folders")->required();
  cmd->add_flag("-v,--verbose", options->verbose, "list the bands that pass too");
  cmd->add_flag("--allow-no-bands", options->allow_no_bands,
                "exit 0 when no run has bands (default: exit 1, nothing was checked)");
  cmd->callback([options]() { SetExitCode(Check(*options)); });
}

}  // namespace tacsim::app
