// tacsim merge SHARD_DIR ... --out DIR [--copy] [--plots]
// Combines the shard folders of one batch (`tacsim batch --shard K/N`) into one batch folder with
// one summary, the same as the unsharded batch's (docs/batch.md).
#include <filesystem>
#include <iostream>

#include "app/commands.h"
#include "campaign/batch_merge.h"
#include "campaign/batch_summary.h"
#include "campaign/run_inputs.h"
#include "campaign/sweep_results.h"

namespace tacsim::app {
namespace {
namespace fs = std::filesystem;

struct MergeOptions {
  std::vector<std::string> shard_dirs;
  std::string out_dir;
  bool copy = false;
  bool quiet = false;
  bool plots = false;  ///< the report's figures too (PNG)
};

// the shards of a sweep: sweep.csv / sweep.md (and with --plots its figure) of the whole sweep
int MergeSweep(const MergeOptions& options, const MergeResult& merged) {
  SweepWritten written;
  try {
    written = WriteSweepResults(options.out_dir, merged.manifest, merged.outcomes, "",
                                options.plots, std::cerr);
  } catch (const std::exception& e) {
    std::cerr << "tacsim merge: no sweep results: " << e.what() << "\n";
    return 1;
  }
  const int failed = CountFailed(merged.outcomes);
  if (!options.quiet) std::cout << OutcomeTable(merged.outcomes);
  std::cout << "tacsim merge: " << options.shard_dirs.size() << " shards of sweep "
            << merged.manifest.sweep->name << ", " << written.tables.points << " points, "
            << merged.outcomes.size() << " runs, " << merged.outcomes.size() - failed << " ok, "
            << failed
            << " failed\n  results: " << (fs::path(options.out_dir) / "sweep.csv").string() << "\n";
  if (!written.figure.empty()) std::cout << "  figure: " << written.figure << "\n";
  return failed > 0 ? 1 : 0;
}

int Merge(const MergeOptions& options) {
  MergeResult merged;
  try {
    merged = MergeShards(options.shard_dirs, options.out_dir, options.copy);
  } catch (const std::exception& e) {
    std::cerr << "tacsim merge: " << e.what() << "\n";
    return 2;
  }
  if (merged.manifest.sweep) return MergeSweep(options, merged);
  const BatchSummary summary = WriteBatchSummary(options.out_dir, merged.outcomes, options.plots,
                                                 options.quiet ? nullptr : &std::cerr);
  const int failed = CountFailed(merged.outcomes);
  if (!options.quiet) std::cout << OutcomeTable(merged.outcomes);
  std::cout << "tacsim merge: " << options.shard_dirs.size() << " shards, "
            << merged.outcomes.size() << " runs, " << merged.outcomes.size() - failed << " ok, "
            << failed << " failed\n";
  return PrintSummaryPaths("tacsim merge", options.out_dir, summary, options.plots,
                           merged.outcomes);
}

}  // namespace

void RegisterMergeCommand(CLI::App* app) {
  const auto [cmd, options] = AddCommand<MergeOptions>(
      app, "merge", "combine the shard folders of a batch (--shard K/N) into one batch folder",
      Merge);
  cmd->add_option("shards", options->shard_dirs, "shard batch folders")->required();
  cmd->add_option("--out", options->out_dir, "merged batch folder")->required();
  cmd->add_flag("--copy", options->copy, "copy run folders instead of hard-linking them");
  cmd->add_flag("--quiet", options->quiet, "no per-run table");
  cmd->add_flag(
      "--plots", options->plots,
      "also draw the report's figures (paper Figs. 6-10) into the merged folder's plots/");
}

}  // namespace tacsim::app
