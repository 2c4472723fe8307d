// tacsim check RUN_DIR|BATCH_DIR ...
// Evaluates every run's `expect:` bands (its resolved scenario.yaml) on its metrics.json and, on
// a batch folder, every scenario's `expect_batch:` bands on summary.json's statistics pooled over
// its trials; lists each failed band with the measured value. Exit 0 all pass, 1 a band failed
// or a run did not finish ok, 2 bad input (no run folder, unreadable files).
#include <iostream>

#include "app/band_line.h"
#include "app/commands.h"
#include "app/pooled_check.h"
#include "campaign/run_inputs.h"
#include "campaign/run_status.h"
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
  CheckedRun run;  ///< for the pooled bands of its batch
};

// `in_batch`: the run is checked as part of a batch folder, which checks its expect_batch:
RunVerdict CheckRun(const std::string& dir, bool in_batch, const CheckOptions& options) {
  const Scenario scenario = LoadRunScenario(dir, {}, "", nullptr);
  const nlohmann::json metrics = LoadMetricsJson(dir);
  RunVerdict verdict;
  verdict.run = {scenario.name, scenario.expect_batch};
  std::vector<std::string> lines;
  const std::string status = metrics.value("status", std::string("?"));
  if (!IsOk(status)) {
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
    lines.push_back(BandLine(check));
  }
  std::cout << dir << ": " << verdict.bands << " bands, " << verdict.failed << " failed";
  if (scenario.expect.empty()) std::cout << " (the scenario has no expect: bands)";
  if (!in_batch && !scenario.expect_batch.empty()) {
    // a pool of one trial is no pool: the pooled bands are a batch's only
    std::cout << " (its " << scenario.expect_batch.size()
              << " expect_batch: bands not checked: they need a batch folder)";
  }
  std::cout << "\n";
  for (const std::string& line : lines) std::cout << line << "\n";
  return verdict;
}

struct CheckTotals {
  size_t runs = 0;
  int bands = 0;
  int failed_runs = 0;
  PooledVerdict pooled;
};

// the runs of one folder argument, then its pooled bands when it is a batch folder
void CheckFolder(const std::string& dir, const CheckOptions& options, CheckTotals* totals) {
  const std::vector<std::string> runs = FindRunFolders(dir, "metrics.json");
  const bool is_batch = runs.size() != 1 || runs.front() != dir;
  std::vector<CheckedRun> checked;
  for (const std::string& run : runs) {
    RunVerdict verdict = CheckRun(run, is_batch, options);
    ++totals->runs;
    totals->bands += verdict.bands;
    if (verdict.failed > 0) ++totals->failed_runs;
    checked.push_back(std::move(verdict.run));
  }
  if (!is_batch) return;
  const PooledVerdict pooled = CheckPooledBands(dir, checked, options.verbose, std::cout);
  totals->pooled.scenarios += pooled.scenarios;
  totals->pooled.bands += pooled.bands;
  totals->pooled.failed += pooled.failed;
}

int Check(const CheckOptions& options) {
  CheckTotals totals;
  try {
    for (const std::string& dir : options.dirs) {
      FindRunFolders(dir, "metrics.json");  // every folder named must hold runs, before any check
    }
    for (const std::string& dir : options.dirs) CheckFolder(dir, options, &totals);
  } catch (const std::exception& e) {
    std::cerr << "tacsim check: " << e.what() << "\n";
    return 2;
  }
  std::cout << "tacsim check: " << totals.runs << " runs, " << totals.bands << " bands, "
            << totals.failed_runs << " runs failed";
  if (totals.pooled.scenarios > 0) {
    std::cout << "; " << totals.pooled.scenarios << " scenarios pooled, " << totals.pooled.bands
              << " pooled bands, " << totals.pooled.failed << " failed";
  }
  std::cout << "\n";
  if (totals.failed_runs > 0 || totals.pooled.failed > 0) return 1;
  if (totals.bands + totals.pooled.bands == 0 && !options.allow_no_bands) {
    // a check of nothing must not look like a pass
    std::cerr << "tacsim check: no run has expect: bands (use --allow-no-bands to accept)\n";
    return 1;
  }
  return 0;
}

}  // namespace

void RegisterCheckCommand(CLI::App* app) {
  const auto [cmd, options] = AddCommand<CheckOptions>(
      app, "check",
      "evaluate the scenarios' expect: bands on run or batch folders and their expect_batch: "
      "bands pooled over a batch's trials (exit 1 on a miss)",
      Check);
  cmd->add_option("runs", options->dirs, "run folders or batch folders")->required();
  cmd->add_flag("-v,--verbose", options->verbose, "list the bands that pass too");
  cmd->add_flag("--allow-no-bands", options->allow_no_bands,
                "exit 0 when no run has bands (default: exit 1, nothing was checked)");
}

}  // namespace tacsim::app
