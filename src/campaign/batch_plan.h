#pragma once
// The run list of `tacsim batch`: scenario files x trials expanded into a deterministic ordered
// list of runs (file order as given, a folder's *.yaml sorted by name, then seed), and the
// deterministic shards of it (`--shard K/N`: run i belongs to shard i mod N + 1).

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace tacsim::app {

/// One run of a batch.
struct PlannedRun {
  int index = 0;              ///< position in the full (unsharded) plan
  std::string scenario_file;  ///< absolute path of the scenario YAML
  std::string name;           ///< scenario name
  int64_t seed = 0;
  std::string dir;  ///< run folder name inside the batch folder: `<name>-seed<N>`
  int point = -1;   ///< sweep point (campaign/sweep_plan.h); -1 in a plain batch
  std::vector<std::string> overrides;  ///< this run's own `--set` (a sweep point's axes)
};

/// What the user asked for.
struct BatchRequest {
  std::vector<std::string> inputs;     ///< scenario files and folders (every *.yaml in it)
  std::optional<int> trials;           ///< overrides each file's `trials:`
  std::optional<int64_t> seed_base;    ///< overrides each file's `seed:` (first seed)
  std::vector<std::string> overrides;  ///< `--set key.path=value`, passed to every run
};

/// A shard: the k-th (1-based) of n.
struct Shard {
  int k = 1;
  int n = 1;
};

/// The whole batch: scenario files and every run in order.
struct BatchPlan {
  std::vector<std::string> scenario_files;  ///< absolute, in plan order
  std::vector<PlannedRun> runs;
  /// "FILE: KEY ... outside the operating envelope" and short-duration lines, once per file
  std::vector<std::string> warnings;
};

/// Expands `request` (every scenario is read and validated with the overrides first).
/// @throws ScenarioError (file:line:col messages) for a bad scenario, std::invalid_argument for
///         a missing input, a folder without *.yaml, a bad --trials or two runs with the same
///         folder name.
BatchPlan MakeBatchPlan(const BatchRequest& request);

/// The scenario files of one input: the file itself, or a folder's *.yaml sorted by name
/// (absolute paths). @throws std::invalid_argument for a missing input or an empty folder.
std::vector<std::string> ScenarioFilesOf(const std::string& input);

/// Parses "K/N" (1 <= K <= N). @throws std::invalid_argument.
Shard ParseShard(const std::string& text);

/// The runs of `plan` that belong to `shard`, in plan order.
std::vector<PlannedRun> ShardRuns(const BatchPlan& plan, const Shard& shard);

}  // namespace tacsim::app
