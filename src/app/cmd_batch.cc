// tacsim batch SCENARIO.yaml|DIR ... [--trials N] [-j JOBS] [--out DIR] [--shard K/N]
//   [--seed-base N] [--set key.path=value ...] [--plots] [--quiet] [--timing]
// Expands scenarios x trials into an ordered run list, runs each as its own `tacsim run` process
// with a pool of -j workers, resumes into an existing batch folder (runs with metrics.json are
// skipped), and writes summary.md/csv/json, with --plots also the figures (docs/batch.md).
#include <chrono>
#include <filesystem>
#include <iostream>

#include "app/commands.h"
#include "app/runner_options.h"
#include "campaign/batch_execute.h"
#include "campaign/batch_manifest.h"
#include "campaign/batch_plan.h"
#include "campaign/batch_summary.h"
#include "campaign/exit_status.h"
#include "campaign/plot_session.h"
#include "campaign/run_claim.h"
#include "campaign/run_folder.h"
#include "campaign/run_inputs.h"
#include "campaign/run_outcome.h"

namespace tacsim::app {
namespace {
namespace fs = std::filesystem;

struct BatchOptions {
  BatchRequest request;
  int trials = 0;
  int64_t seed_base = 0;
  std::string out_dir;
  RunnerOptions runner;
  bool plots = false;  ///< the report's figures too (PNG)
};

// runs/<first input's stem>, with the shard appended when sharded
std::string DefaultOutDir(const BatchOptions& options, const Shard& shard) {
  std::string stem = fs::path(options.request.inputs.front()).lexically_normal().stem().string();
  if (stem.empty() || stem == ".") stem = "batch";
  return (fs::path("runs") / (stem + ShardFolderSuffix(shard))).string();
}

int Batch(BatchOptions options, CLI::App* cmd) {
  if (cmd->count("--trials") > 0) options.request.trials = options.trials;
  if (cmd->count("--seed-base") > 0) options.request.seed_base = options.seed_base;
  const int jobs = JobsOrCores(options.runner.jobs);
  RunnerShard shard;
  try {
    shard = PrepareRunnerShard(options.runner, [&](BatchManifest* manifest) {
      manifest->plan = MakeBatchPlan(options.request);
      manifest->overrides = options.request.overrides;
      for (const std::string& warning : manifest->plan.warnings) {
        std::cerr << "tacsim batch: warning: " << warning << "\n";
      }
      return options.out_dir.empty() ? DefaultOutDir(options, manifest->shard) : options.out_dir;
    });
  } catch (const std::exception& e) {
    return FailWith("tacsim batch", e);
  }
  std::string shard_note;
  if (shard.manifest.shard.n > 1) {
    shard_note = " (shard " + std::to_string(shard.manifest.shard.k) + "/" +
                 std::to_string(shard.manifest.shard.n) + " of " +
                 std::to_string(shard.manifest.plan.runs.size()) + ")";
  }
  const auto start = std::chrono::steady_clock::now();
  std::ostream* report_progress = options.runner.quiet ? nullptr : &std::cerr;
  // with --plots the report's interpreter starts once the last runs fly, on the core they
  // leave idle, so that its imports are done when the report begins
  PlotSession plotting;
  ExecuteOptions execute{jobs, options.runner.quiet, "tacsim batch", options.runner.mcap, {}};
  if (options.plots) {
    execute.on_tail = [&] {
      StartReportPlotting(BatchReportRequest(shard.out_dir, true, report_progress), &plotting);
    };
  }
  ExecuteResult executed;
  int exit_code = 0;
  if (!ExecuteRunsOrReport(shard.runs, options.request.overrides, shard.out_dir, execute,
                           shard_note, &executed, &exit_code)) {
    return exit_code;
  }
  const std::vector<RunOutcome>& outcomes = executed.outcomes;

  // every run has finished (here or in another runner on this folder); the summary is built
  // from the folders, so each runner writes the same one, one at a time
  double total_wall_s = 0.0;
  BatchSummary summary;
  {
    const FolderLock lock(shard.out_dir, ".results.lock");
    summary = WriteBatchSummary(shard.out_dir, outcomes, options.plots, report_progress, &plotting);
    total_wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    WriteManifestWithTiming(shard.out_dir, executed, jobs, total_wall_s, "tacsim batch",
                            &shard.manifest);
  }

  const int failed = CountFailed(outcomes);
  int incomplete = 0;
  for (const RunOutcome& o : outcomes) incomplete += o.ok && !o.MissionCompleted() ? 1 : 0;
  if (!options.runner.quiet) std::cout << OutcomeTable(outcomes);
  std::cout << "tacsim batch: " << shard.runs.size() << " runs, " << shard.runs.size() - failed
            << " ok, " << failed << " failed, " << incomplete << " missions not completed ("
            << executed.started << " run now, " << ByOtherNote(executed) << executed.skipped
            << " skipped)\n";
  if (options.runner.timing) PrintTiming("tacsim batch", executed, jobs, total_wall_s, "summary");
  return PrintSummaryPaths("tacsim batch", shard.out_dir, summary, options.plots, outcomes);
}

}  // namespace

void RegisterBatchCommand(CLI::App* app) {
  auto options = std::make_shared<BatchOptions>();
  CLI::App* cmd = app->add_subcommand(
      "batch", "run scenarios x trials headless, one process per run, into a batch folder");
  cmd->add_option("scenarios", options->request.inputs,
                  "scenario files, or folders (every *.yaml in them)")
      ->required();
  cmd->add_option("--trials", options->trials, "runs per scenario (default: its `trials:`)");
  AddJobsOption(cmd, &options->runner);
  cmd->add_option("--out", options->out_dir,
                  "batch folder (default runs/<first input's name>[-shardKofN])");
  AddShardOption(cmd, &options->runner);
  cmd->add_option("--seed-base", options->seed_base,
                  "first seed of every scenario (default: its `seed:`)");
  cmd->add_option("--set", options->request.overrides,
                  "override key.path=value in every run (YAML value)");
  AddQuietAndTimingOptions(cmd, &options->runner);
  cmd->add_flag("--plots", options->plots,
                "also draw the report's figures (paper Figs. 6-10) into the batch folder's plots/");
  AddMcapOption(cmd, &options->runner);
  cmd->callback([options, cmd]() { SetExitCode(Batch(*options, cmd)); });
}

}  // namespace tacsim::app
