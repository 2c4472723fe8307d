#include "app/runner_options.h"

#include "campaign/batch_execute.h"

namespace tacsim::app {

RunnerShard PrepareRunnerShard(const RunnerOptions& options,
                               const std::function<std::string(BatchManifest*)>& plan) {
  RunnerShard shard;
  shard.manifest.shard = ParseShard(options.shard);
  shard.out_dir = plan(&shard.manifest);
  shard.runs = PrepareShard(shard.out_dir, &shard.manifest);
  return shard;
}

void AddJobsOption(CLI::App* command, RunnerOptions* options) {
  command->add_option("-j,--jobs", options->jobs, "parallel runs (default: number of cores)");
}

void AddShardOption(CLI::App* command, RunnerOptions* options) {
  command->add_option("--shard", options->shard, "run only shard K of N (K/N, 1-based)");
}

void AddQuietAndTimingOptions(CLI::App* command, RunnerOptions* options) {
  command->add_flag("--quiet", options->quiet, "no progress lines and no table");
  command->add_flag("--timing", options->timing, "print a wall/CPU time line");
}

void AddMcapOption(CLI::App* command, RunnerOptions* options) {
  command->add_flag("--mcap", options->mcap,
                    "each run also writes run.mcap for Foxglove (docs/foxglove.md)");
}

}  // namespace tacsim::app
