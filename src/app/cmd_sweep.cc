// tacsim sweep SWEEP.yaml [--out DIR] [-j N] [--shard K/N] [--metric M] [--no-plots] [--quiet]
//   [--timing] [--mcap]
// Expands a sweep file (axes x design x trials, docs/sweep.md) into a batch plan, checks every
// point before anything runs, runs it through the batch runner (one process per run, -j, resume,
// shards) and writes sweep.csv, sweep.md and the figure of one metric.
#include <chrono>
#include <filesystem>
#include <iostream>

#include "app/commands.h"
#include "app/runner_options.h"
#include "campaign/batch_execute.h"
#include "campaign/batch_summary.h"
#include "campaign/exit_status.h"
#include "campaign/run_claim.h"
#include "campaign/run_folder.h"
#include "campaign/sweep_plan.h"
#include "campaign/sweep_results.h"

namespace tacsim::app {
namespace {
namespace fs = std::filesystem;

struct SweepOptions {
  std::string file;
  std::string out_dir;
  RunnerOptions runner;
  std::string metric;
  bool no_plots = false;
};

// runs/sweep-<name>, with the shard appended when sharded
std::string DefaultOutDir(const SweepSpec& spec, const Shard& shard) {
  return (fs::path("runs") / ("sweep-" + spec.name + ShardFolderSuffix(shard))).string();
}

int Sweep(const SweepOptions& options) {
  const int jobs = JobsOrCores(options.runner.jobs);
  RunnerShard shard;
  try {
    shard = PrepareRunnerShard(options.runner, [&](BatchManifest* manifest) {
      const SweepSpec spec = LoadSweepFile(options.file);
      SweepPlan sweep = MakeSweepPlan(spec);
      manifest->plan = std::move(sweep.plan);
      manifest->sweep = std::move(sweep.manifest);
      manifest->overrides = spec.overrides;
      // an unknown --metric is bad input before anything runs
      if (!options.metric.empty()) CheckSweepMetric(options.metric);
      const std::vector<std::string>& warnings = manifest->plan.warnings;
      const size_t shown = std::min<size_t>(warnings.size(), 5);
      for (size_t i = 0; i < shown && !options.runner.quiet; ++i) {
        std::cerr << "tacsim sweep: warning: " << warnings[i] << "\n";
      }
      if (warnings.size() > shown && !options.runner.quiet) {
        std::cerr << "tacsim sweep: warning: ... and " << warnings.size() - shown
                  << " more points outside the operating envelope\n";
      }
      return options.out_dir.empty() ? DefaultOutDir(spec, manifest->shard) : options.out_dir;
    });
  } catch (const std::exception& e) {
    return FailWith("tacsim sweep", e);
  }
  std::string note = " (" + std::to_string(shard.manifest.sweep->points.size()) + " points";
  if (shard.manifest.shard.n > 1) {
    note += ", shard " + std::to_string(shard.manifest.shard.k) + "/" +
            std::to_string(shard.manifest.shard.n) + " of " +
            std::to_string(shard.manifest.plan.runs.size()) + " runs";
  }
  note += ")";

  const auto start = std::chrono::steady_clock::now();
  ExecuteResult executed;
  int exit_code = 0;
  if (!ExecuteRunsOrReport(
          shard.runs, shard.manifest.overrides, shard.out_dir,
          ExecuteOptions{jobs, options.runner.quiet, "tacsim sweep", options.runner.mcap, {}}, note,
          &executed, &exit_code)) {
    return exit_code;
  }
  // every run has finished (here or in another runner on this folder): the results come from the
  // folders, so each runner writes the same ones, one at a time
  SweepWritten written;
  double total_wall_s = 0.0;
  {
    const FolderLock lock(shard.out_dir, ".results.lock");
    try {
      written = WriteSweepResults(shard.out_dir, shard.manifest, executed.outcomes, options.metric,
                                  !options.no_plots, std::cerr);
    } catch (const std::exception& e) {
      std::cerr << "tacsim sweep: no results: " << e.what() << "\n";
      return 1;
    }
    total_wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    WriteManifestWithTiming(shard.out_dir, executed, jobs, total_wall_s, "tacsim sweep",
                            &shard.manifest);
  }
  const int failed = CountFailed(executed.outcomes);
  if (!options.runner.quiet) std::cout << OutcomeTable(executed.outcomes);
  std::cout << "tacsim sweep: " << written.tables.points << " points, " << shard.runs.size()
            << " runs, " << shard.runs.size() - failed << " ok, " << failed << " failed, "
            << written.tables.incomplete_points << " points not fully completed ("
            << executed.started << " run now, " << ByOtherNote(executed) << executed.skipped
            << " skipped)\n";
  if (options.runner.timing) {
    PrintTiming("tacsim sweep", executed, jobs, total_wall_s, "results and figure");
  }
  std::cout << "  results: " << (fs::path(shard.out_dir) / "sweep.csv").string() << "\n";
  if (!written.figure.empty()) std::cout << "  figure: " << written.figure << "\n";
  // a failed run is a failure; missions that did not complete are what a sweep maps (exit 0)
  return failed > 0 ? 1 : 0;
}

}  // namespace

void RegisterSweepCommand(CLI::App* app) {
  const auto [cmd, options] = AddCommand<SweepOptions>(
      app, "sweep",
      "run a parameter sweep (axes x design x trials) into sweep.csv, sweep.md and a map", Sweep);
  cmd->add_option("sweep", options->file, "sweep file (docs/sweep.md)")->required();
  cmd->add_option("--out", options->out_dir,
                  "sweep folder (default runs/sweep-<name>[-shardKofN])");
  AddJobsOption(cmd, &options->runner);
  AddShardOption(cmd, &options->runner);
  cmd->add_option("--metric", options->metric,
                  "metric of the figure (default: the sweep's metric:, else coverage_pct)");
  cmd->add_flag("--no-plots", options->no_plots, "sweep.csv and sweep.md only");
  AddQuietAndTimingOptions(cmd, &options->runner);
  AddMcapOption(cmd, &options->runner);
}

}  // namespace tacsim::app
