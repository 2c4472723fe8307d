#pragma once
// The options `tacsim batch` and `tacsim sweep` share: how their runs are run (campaign/
// batch_execute.h) and reported. One text for each; each command adds them where its help lists
// them.

#include <CLI/CLI.hpp>
#include <string>

namespace tacsim::app {

struct RunnerOptions {
  int jobs = 0;               ///< -j: parallel runs (0: one per core)
  std::string shard = "1/1";  ///< --shard K/N
  bool quiet = false;
  bool timing = false;
  bool mcap = false;  ///< each run also writes run.mcap (tacsim run --mcap)
};

/// -j,--jobs
void AddJobsOption(CLI::App* command, RunnerOptions* options);
/// --shard
void AddShardOption(CLI::App* command, RunnerOptions* options);
/// --quiet and --timing
void AddQuietAndTimingOptions(CLI::App* command, RunnerOptions* options);
/// --mcap
void AddMcapOption(CLI::App* command, RunnerOptions* options);

}  // namespace tacsim::app
