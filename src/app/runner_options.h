#pragma once
// The options `tacsim batch` and `tacsim sweep` share: how their runs are run (campaign/
// batch_execute.h) and reported. One text for each; each command adds them where its help lists
// them.

#include <CLI/CLI.hpp>
#include <functional>
#include <string>
#include <vector>

#include "campaign/batch_manifest.h"
#include "campaign/batch_plan.h"

namespace tacsim::app {

struct RunnerOptions {
  int jobs = 0;               ///< -j: parallel runs (0: one per core)
  std::string shard = "1/1";  ///< --shard K/N
  bool quiet = false;
  bool timing = false;
  bool mcap = false;  ///< each run also writes run.mcap (tacsim run --mcap)
};

/// A runner's share of its campaign as its command line resolves it, before any run starts.
struct RunnerShard {
  BatchManifest manifest;  ///< the plan and this runner's shard
  std::string out_dir;
  std::vector<PlannedRun> runs;  ///< the shard's runs, in plan order
};

/// Parses --shard into the manifest, has `plan` fill the rest of it (the plan, the overrides, a
/// sweep's points) and name the folder, and prepares the folder's shard (PrepareShard). Throws
/// on bad input, the shard's before the plan's.
RunnerShard PrepareRunnerShard(const RunnerOptions& options,
                               const std::function<std::string(BatchManifest*)>& plan);

/// -j,--jobs
void AddJobsOption(CLI::App* command, RunnerOptions* options);
/// --shard
void AddShardOption(CLI::App* command, RunnerOptions* options);
/// --quiet and --timing
void AddQuietAndTimingOptions(CLI::App* command, RunnerOptions* options);
/// --mcap
void AddMcapOption(CLI::App* command, RunnerOptions* options);

}  // namespace tacsim::app
