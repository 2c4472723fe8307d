#include "campaign/batch_execute.h"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <list>
#include <map>
#include <set>
#include <thread>

#include "campaign/batch_runner.h"
#include "campaign/exit_status.h"
#include "campaign/progress.h"
#include "campaign/run_claim.h"
#include "campaign/run_folder.h"
#include "campaign/run_inputs.h"

namespace tacsim::app {
namespace fs = std::filesystem;

void PrepareBatchFolder(const std::string& out, const BatchManifest& manifest) {
  std::error_code error;
  fs::create_directories(out, error);
  if (error) throw OutputError(out + ": cannot create batch folder: " + error.message());
  // two runners starting on one folder: one writes batch.json, the other checks it
  const FolderLock lock(out, ".manifest.lock");
  if (fs::exists(fs::path(out) / "batch.json", error)) {
    if (!SameBatch(LoadManifest(out), manifest)) {
      throw InputError(out +
                       ": holds a different batch (other scenarios, seeds, --set, sweep points or "
                       "shard); use another --out");
    }
    return;
  }
  WriteFileAtomic((fs::path(out) / "batch.json").string(), ManifestToJson(manifest).dump(2) + "\n");
}

std::vector<PlannedRun> PrepareShard(const std::string& out, BatchManifest* manifest) {
  std::vector<PlannedRun> runs = ShardRuns(manifest->plan, manifest->shard);
  for (const PlannedRun& run : runs) manifest->run_dirs.push_back(run.dir);
  PrepareBatchFolder(out, *manifest);
  return runs;
}

std::string ShardFolderSuffix(const Shard& shard) {
  if (shard.n <= 1) return "";
  return "-shard" + std::to_string(shard.k) + "of" + std::to_string(shard.n);
}

namespace {

// what a run's run_failure.json was when this invocation started: a record that differs later was
// written by another runner meanwhile (its outcome, not a stale one to run again)
struct FailureStamp {
  bool exists = false;
  uintmax_t size = 0;
  fs::file_time_type mtime{};
  bool operator==(const FailureStamp& o) const {
    return exists == o.exists && size == o.size && mtime == o.mtime;
  }
};

FailureStamp StampOf(const fs::path& run_dir) {
  std::error_code error;
  const fs::path record = run_dir / "run_failure.json";
  FailureStamp stamp;
  stamp.mtime = fs::last_write_time(record, error);
  if (error) return {};
  stamp.size = fs::file_size(record, error);
  stamp.exists = !error;
  return stamp;
}

// the runs to (re)run; a complete one is kept (resume) and read back as a skipped outcome
std::vector<size_t> RunsToDo(const std::vector<PlannedRun>& runs, const std::string& out,
                             const ClaimFolder& claims, ExecuteResult* result,
                             std::vector<FailureStamp>* stamps) {
  std::vector<size_t> todo;
  for (size_t i = 0; i < runs.size(); ++i) {
    const fs::path run_dir = fs::path(out) / runs[i].dir;
    if (RunComplete(run_dir.string())) {
      claims.RemoveStale(runs[i].dir);
      result->outcomes[i] = ReadCompleteRun(run_dir.string());
      result->outcomes[i].skipped = true;
      continue;
    }
    (*stamps)[i] = StampOf(run_dir);
    todo.push_back(i);
  }
  return todo;
}

// `tacsim run` of one planned run: the batch's --set overrides first, then the run's own
std::vector<std::string> RunCommandLine(const std::string& exe, const PlannedRun& run,
                                        const fs::path& run_dir,
                                        const std::vector<std::string>& overrides, bool mcap) {
  std::vector<std::string> argv = {exe,
                                   "run",
                                   run.scenario_file,
                                   "--seed",
                                   std::to_string(run.seed),
                                   "--out",
                                   run_dir.string(),
                                   "--force"};
  if (mcap) argv.push_back("--mcap");
  for (const std::vector<std::string>* sets : {&overrides, &run.overrides}) {
    for (const std::string& set : *sets) {
      argv.push_back("--set");
      argv.push_back(set);
    }
  }
  return argv;
}

// Hands the pending runs to the pool one by one, each claimed first, and records their outcomes:
// a run another runner holds is left to it and looked at again until it finishes there.
class RunScheduler {
 public:
  RunScheduler(const std::vector<PlannedRun>& runs, const std::vector<std::string>& overrides,
               const std::string& out, const ExecuteOptions& options, const std::string& exe,
               const ClaimFolder& claims, const std::vector<FailureStamp>& stamps,
               const std::vector<size_t>& todo, Progress* progress, ExecuteResult* result)
      : runs_(runs),
        overrides_(overrides),
        out_(out),
        options_(options),
        exe_(exe),
        claims_(claims),
        stamps_(stamps),
        progress_(progress),
        result_(result),
        pending_(todo.begin(), todo.end()) {}

  // the pool's `next`: the next run claimed and its command, or wait, or done
  PoolNext Next(ChildCommand* command, size_t* id) {
    if (pending_.empty()) return PoolNext::kDone;
    // runs held by another runner are looked at again a few times a second, not every poll
    const auto now = std::chrono::steady_clock::now();
    if (now - last_scan_ < std::chrono::milliseconds(200)) return PoolNext::kWait;
    for (auto it = pending_.begin(); it != pending_.end();) {
      const size_t i = *it;
      if (DoneByOther(i)) {
        it = pending_.erase(it);
        continue;
      }
      RunClaim claim = Claim(i);
      if (!claim.held()) {
        ++it;
        continue;
      }
      // finished by another runner between the look above and the claim
      if (DoneByOther(i)) {
        it = pending_.erase(it);
        continue;
      }
      Start(i, std::move(claim), command);
      pending_.erase(it);
      *id = i;
      return PoolNext::kStart;
    }
    last_scan_ = now;
    return pending_.empty() ? PoolNext::kDone : PoolNext::kWait;
  }

  // the pool's `on_done`
  void Finish(size_t i, const ChildResult& child) {
    result_->outcomes[i] =
        FinishRun(runs_[i], (fs::path(out_) / runs_[i].dir).string(), log_paths_[i], child);
    held_.erase(i);  // released once the run's folder holds its outcome
    ++result_->started;
    result_->runs_cpu_s += child.cpu_time_s;
    progress_->Finished(result_->outcomes[i]);
  }

 private:
  void FinishedElsewhere(size_t i, RunOutcome outcome) {
    outcome.elsewhere = true;
    result_->outcomes[i] = std::move(outcome);
    ++result_->by_other;
    progress_->FinishedElsewhere(result_->outcomes[i]);
  }

  // a run another runner finished: its metrics.json, or a run_failure.json written meanwhile
  bool DoneByOther(size_t i) {
    const fs::path run_dir = fs::path(out_) / runs_[i].dir;
    if (RunComplete(run_dir.string())) {
      claims_.RemoveStale(runs_[i].dir);
      FinishedElsewhere(i, ReadCompleteRun(run_dir.string()));
      return true;
    }
    if (const FailureStamp now = StampOf(run_dir); now.exists && !(now == stamps_[i])) {
      if (std::optional<RunOutcome> failure = ReadFailureRecord(run_dir.string())) {
        failure->dir = runs_[i].dir;
        FinishedElsewhere(i, std::move(*failure));
        return true;
      }
    }
    return false;
  }

  // run i's claim, not held when another runner holds it (noted once per runner)
  RunClaim Claim(size_t i) {
    ClaimFolder::Attempt attempt;
    if (std::optional<ClaimHolder> holder = claims_.LiveHolder(runs_[i].dir)) {
      attempt.holder = *holder;
    } else {
      attempt = claims_.TryClaim(runs_[i].dir);
    }
    if (!attempt.claim.held()) {
      const std::string who = attempt.holder.Describe();
      const std::string key = std::to_string(attempt.holder.pid) + "@" + attempt.holder.host;
      if (holders_seen_.insert(key).second && !options_.quiet) {
        progress_->Note("another runner (" + who + ") is running " + runs_[i].dir +
                        "; its runs are left to it");
      }
      return std::move(attempt.claim);
    }
    if (attempt.took_over && !options_.quiet) {
      progress_->Note("taking over " + runs_[i].dir + " from a runner that is gone (" +
                      attempt.stale.Describe() + ")");
    }
    return std::move(attempt.claim);
  }

  // clears run i's folder and fills its command; the claim is held until the run finishes
  void Start(size_t i, RunClaim claim, ChildCommand* command) {
    const fs::path run_dir = fs::path(out_) / runs_[i].dir;
    std::error_code error;
    fs::remove(run_dir / "run_failure.json", error);
    fs::create_directories(run_dir, error);
    if (error) throw OutputError(run_dir.string() + ": cannot create: " + error.message());
    command->argv = RunCommandLine(exe_, runs_[i], run_dir, overrides_, options_.mcap);
    command->log_path = (run_dir / "run.log").string();
    // the child keeps the claim's lock held while it lives (also when this process is killed)
    command->inherit_fd = claim.fd();
    log_paths_[i] = command->log_path;
    held_[i] = std::move(claim);
  }

  const std::vector<PlannedRun>& runs_;
  const std::vector<std::string>& overrides_;
  const std::string& out_;
  const ExecuteOptions& options_;
  const std::string& exe_;
  const ClaimFolder& claims_;
  const std::vector<FailureStamp>& stamps_;
  Progress* progress_;
  ExecuteResult* result_;
  std::list<size_t> pending_;        // neither run nor seen finished yet
  std::map<size_t, RunClaim> held_;  // claims of the runs running now
  std::map<size_t, std::string> log_paths_;
  std::set<std::string> holders_seen_;
  std::chrono::steady_clock::time_point last_scan_ =
      std::chrono::steady_clock::now() - std::chrono::seconds(1);
};

}  // namespace

ExecuteResult ExecuteRuns(const std::vector<PlannedRun>& runs,
                          const std::vector<std::string>& overrides, const std::string& out,
                          const ExecuteOptions& options, const std::string& shard_note) {
  const std::string exe = SelfExecutable();
  ExecuteResult result;
  result.outcomes.resize(runs.size());
  // complete runs are kept (resume); the others are (re)run from scratch, each claimed first so
  // that another runner on the same folder never runs it too (campaign/run_claim.h)
  const ClaimFolder claims(out);
  std::vector<FailureStamp> stamps(runs.size());
  const std::vector<size_t> todo = RunsToDo(runs, out, claims, &result, &stamps);
  result.skipped = runs.size() - todo.size();
  if (!options.quiet) {
    std::cerr << options.who << ": " << runs.size() << " runs" << shard_note << " in " << out
              << ": " << result.skipped << " complete before (skipped), " << todo.size()
              << " to run with -j " << options.jobs << "\n";
  }

  const auto start = std::chrono::steady_clock::now();
  Progress progress(static_cast<int>(todo.size()), options.jobs, options.quiet, &std::cerr,
                    options.who);
  RunScheduler scheduler(runs, overrides, out, options, exe, claims, stamps, todo, &progress,
                         &result);
  try {
    result.finished = RunDynamicPool(
        options.jobs,
        [&](ChildCommand* command, size_t* id) { return scheduler.Next(command, id); },
        [&](size_t i) { progress.Started(runs[i].dir); },
        [&](size_t i, const ChildResult& child) { scheduler.Finish(i, child); }, options.on_tail);
  } catch (...) {
    progress.Close();
    throw;
  }
  progress.Close();
  result.runs_wall_s =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return result;
}

int JobsOrCores(int requested) {
  return requested > 0 ? requested
                       : std::max(1, static_cast<int>(std::thread::hardware_concurrency()));
}

bool ExecuteRunsOrReport(const std::vector<PlannedRun>& runs,
                         const std::vector<std::string>& overrides, const std::string& out,
                         const ExecuteOptions& options, const std::string& shard_note,
                         ExecuteResult* result, int* exit_code) {
  try {
    *result = ExecuteRuns(runs, overrides, out, options, shard_note);
  } catch (const OutputError& e) {
    *exit_code = FailWith(options.who, e);
    return false;
  } catch (const std::exception& e) {
    std::cerr << options.who << ": " << e.what() << "\n";
    *exit_code = 1;
    return false;
  }
  if (!result->finished) {
    std::cerr << options.who
              << ": interrupted; run the same command again to resume (complete runs are kept)\n";
    *exit_code = 130;
    return false;
  }
  return true;
}

std::string ByOtherNote(const ExecuteResult& result) {
  if (result.by_other == 0) return "";
  return std::to_string(result.by_other) + " by another runner, ";
}

void PrintTiming(const char* who, const ExecuteResult& result, int jobs, double total_wall_s,
                 const char* results) {
  std::printf(
      "%s: timing: %zu runs with -j %d: runs %.1f s wall, %.1f s CPU; %s %.1f s; total %.1f s\n",
      who, result.started, jobs, result.runs_wall_s, result.runs_cpu_s, results,
      total_wall_s - result.runs_wall_s, total_wall_s);
  std::fflush(stdout);
}

nlohmann::ordered_json TimingJson(const ExecuteResult& result, int jobs, double total_wall_s) {
  return {{"jobs", jobs},
          {"runs_started", result.started},
          {"runs_wall_s", result.runs_wall_s},
          {"runs_cpu_s", result.runs_cpu_s},
          {"total_wall_s", total_wall_s}};
}

void WriteManifestWithTiming(const std::string& out, const ExecuteResult& result, int jobs,
                             double total_wall_s, const char* who, BatchManifest* manifest) {
  manifest->timing = TimingJson(result, jobs, total_wall_s);
  try {
    WriteFileAtomic((fs::path(out) / "batch.json").string(),
                    ManifestToJson(*manifest).dump(2) + "\n");
  } catch (const std::exception& e) {
    std::cerr << who << ": " << e.what() << "\n";
  }
}

}  // namespace tacsim::app
