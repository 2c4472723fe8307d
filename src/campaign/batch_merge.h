#pragma once
// Combining the shard folders of one batch (`tacsim batch --shard K/N`) into one batch folder:
// checks the manifests against each other (same plan, shards 1..N each once, every run present
// and finished in its shard, no run in two shards), then hard-links (or copies) the run folders.

#include <string>
#include <vector>

#include "campaign/batch_manifest.h"
#include "campaign/run_outcome.h"

namespace tacsim::app {

struct MergeResult {
  BatchManifest manifest;            ///< of the merged folder (shard 1/1)
  std::vector<RunOutcome> outcomes;  ///< in plan order
};

/// Merges `shard_dirs` into `out_dir`. `copy` copies files instead of hard-linking them (hard
/// links fall back to copies across file systems).
/// @throws InputError naming the shard and run for a missing, duplicate or unfinished run or a
///         manifest that does not match.
MergeResult MergeShards(const std::vector<std::string>& shard_dirs, const std::string& out_dir,
                        bool copy);

}  // namespace tacsim::app
