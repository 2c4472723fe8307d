#pragma once
// batch.json, the manifest of a batch folder: the scenario files, overrides, the full ordered run
// list, which shard this folder holds and the runs of that shard. `tacsim batch` checks it when it
// resumes into a folder, `tacsim merge` checks shards against each other with it.

#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "campaign/batch_plan.h"

namespace tacsim::app {

/// The sweep a batch folder holds (`tacsim sweep`): enough to rebuild sweep.csv and the figures
/// from the folder alone (`tacsim report`, `tacsim merge`).
struct SweepManifest {
  std::string file;  ///< the sweep file, absolute
  std::string name;
  std::string design;                            ///< grid | random | latin_hypercube
  std::string metric;                            ///< the figures' default metric
  std::vector<std::string> axes;                 ///< axis key paths
  std::vector<std::vector<std::string>> points;  ///< each point's axis values (YAML text)
};

struct BatchManifest {
  BatchPlan plan;                        ///< the full batch, all shards
  std::vector<std::string> overrides;    ///< `--set` of every run
  Shard shard;                           ///< the shard this folder holds (1/1 = all)
  std::vector<std::string> run_dirs;     ///< this folder's runs, in plan order
  std::vector<std::string> merged_from;  ///< shard folders, for a merged batch
  nlohmann::ordered_json timing;         ///< wall/CPU time of the last invocation (informative)
  std::optional<SweepManifest> sweep;    ///< set for a sweep folder
};

nlohmann::ordered_json ManifestToJson(const BatchManifest& manifest);

/// Reads `dir`/batch.json. @throws InputError naming the file.
BatchManifest LoadManifest(const std::string& dir);

/// True when both describe the same runs of the same batch (ignores timing and merged_from).
bool SameBatch(const BatchManifest& a, const BatchManifest& b);

}  // namespace tacsim::app
