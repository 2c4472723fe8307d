#pragma once
// The part `tacsim batch` and `tacsim sweep` share: the batch folder and its manifest (resume
// checks), one `tacsim run` child process per run with -j workers, the progress line and the
// outcome of every run (complete runs of an earlier invocation are kept and skipped).

#include <functional>
#include <string>
#include <vector>

#include "campaign/batch_manifest.h"
#include "campaign/run_outcome.h"

namespace tacsim::app {

/// Creates `out` and writes batch.json, or checks that it holds this very batch (resume).
/// @throws OutputError when it cannot be created, InputError when it holds another batch.
void PrepareBatchFolder(const std::string& out, const BatchManifest& manifest);

/// This shard's runs of manifest->plan, listed in manifest->run_dirs, with `out` prepared for
/// them (PrepareBatchFolder). @throws as PrepareBatchFolder.
std::vector<PlannedRun> PrepareShard(const std::string& out, BatchManifest* manifest);

/// The end of a sharded batch's default folder name: "-shardKofN" ("" when not sharded).
std::string ShardFolderSuffix(const Shard& shard);

/// -j: `requested` when positive, else the number of cores (at least 1).
int JobsOrCores(int requested);

struct ExecuteOptions {
  int jobs = 1;
  bool quiet = false;
  std::string who = "tacsim batch";  ///< prefix of the messages
  bool mcap = false;                 ///< `tacsim run --mcap`: each run also writes run.mcap
  /// runs once when every run has been started and a worker is free (RunDynamicPool's on_tail):
  /// the batch starts its plotting interpreter there, on the core the last runs leave idle
  std::function<void()> on_tail;
};

struct ExecuteResult {
  std::vector<RunOutcome> outcomes;  ///< per run, in the order given
  bool finished = false;             ///< false when interrupted (SIGINT / SIGTERM)
  size_t started = 0;                ///< runs run now
  size_t by_other = 0;               ///< runs another runner on the folder ran meanwhile
  size_t skipped = 0;                ///< complete before (resume)
  double runs_wall_s = 0.0;
  double runs_cpu_s = 0.0;
};

/// Runs `runs` (this folder's, in plan order) into `out`: `tacsim run FILE --seed N --out
/// out/DIR --force` with `overrides` and then each run's own overrides as `--set`. Each run is
/// claimed first (campaign/run_claim.h): runs another runner on `out` holds are left to it and
/// waited for, and their outcome is read from their folders when it has finished them; a run whose
/// holder is gone (killed) is taken over. On return every run has finished, here or there.
/// @throws OutputError when a run folder cannot be created.
ExecuteResult ExecuteRuns(const std::vector<PlannedRun>& runs,
                          const std::vector<std::string>& overrides, const std::string& out,
                          const ExecuteOptions& options, const std::string& shard_note);

/// ExecuteRuns for a command: a failure or an interruption is reported on stderr (prefixed with
/// options.who) and gives the command's exit status in *exit_code (1, 130); returns false then.
bool ExecuteRunsOrReport(const std::vector<PlannedRun>& runs,
                         const std::vector<std::string>& overrides, const std::string& out,
                         const ExecuteOptions& options, const std::string& shard_note,
                         ExecuteResult* result, int* exit_code);

/// "N by another runner, " when another runner ran some of the runs meanwhile, else "".
std::string ByOtherNote(const ExecuteResult& result);

/// --timing: "WHO: timing: N runs with -j J: runs W s wall, C s CPU; RESULTS R s; total T s" on
/// stdout, `results` naming what was written after the runs.
void PrintTiming(const char* who, const ExecuteResult& result, int jobs, double total_wall_s,
                 const char* results);

/// The batch.json timing object of an invocation.
nlohmann::ordered_json TimingJson(const ExecuteResult& result, int jobs, double total_wall_s);

/// Records the timing in `manifest` and rewrites `out`/batch.json; a write that fails is printed
/// (prefixed by `who`) and does not fail the command: the run folders hold the results.
void WriteManifestWithTiming(const std::string& out, const ExecuteResult& result, int jobs,
                             double total_wall_s, const char* who, BatchManifest* manifest);

}  // namespace tacsim::app
