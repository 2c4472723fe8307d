#include "campaign/batch_execute.h"

#include <algorithm>
#include <chrono>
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
  std::vector<size_t> todo;
  std::vector<FailureStamp> stamps(runs.size());
  for (size_t i = 0; i < runs.size(); ++i) {
    const fs::path run_dir = fs::path(out) / runs[i].dir;
    if (RunComplete(run_dir.string())) {
      result.outcomes[i] = ReadCompleteRun(run_dir.string());
      result.outcomes[i].skipped = true;
      continue;
    }
    stamps[i] = StampOf(run_dir);
    todo.push_back(i);
  }
  result.skipped = runs.size() - todo.size();
  if (!options.quiet) {
    std::cerr << options.who << ": " << runs.size() << " runs" << shard_note << " in " << out
              << ": " << result.skipped << " complete before (skipped), " << todo.size()
              << " to run with -j " << options.jobs << "\n";
  }

  const auto start = std::chrono::steady_clock::now();
  Progress progress(static_cast<int>(todo.size()), options.jobs, options.quiet, &std::cerr,
                    options.who);
  std::list<size_t> pending(todo.begin(), todo.end());  // neither run nor seen finished yet
  std::map<size_t, RunClaim> held;                      // claims of the runs running now
  std::map<size_t, std::string> log_paths;
  std::set<std::string> holders_seen;
  auto last_scan = std::chrono::steady_clock::now() - std::chrono::seconds(1);
  const auto finished_elsewhere = [&](size_t i, RunOutcome outcome) {
    outcome.elsewhere = true;
    result.outcomes[i] = std::move(outcome);
    ++result.by_other;
    progress.FinishedElsewhere(result.outcomes[i]);
  };
  // a run another runner finished: its metrics.json, or a run_failure.json written meanwhile
  const auto done_by_other = [&](size_t i) {
    const fs::path run_dir = fs::path(out) / runs[i].dir;
    if (RunComplete(run_dir.string())) {
      finished_elsewhere(i, ReadCompleteRun(run_dir.string()));
      return true;
    }
    if (const FailureStamp now = StampOf(run_dir); now.exists && !(now == stamps[i])) {
      if (std::optional<RunOutcome> failure = ReadFailureRecord(run_dir.string())) {
        failure->dir = runs[i].dir;
        finished_elsewhere(i, std::move(*failure));
        return true;
      }
    }
    return false;
  };
  const auto next = [&](ChildCommand* command, size_t* id) {
    if (pending.empty()) return PoolNext::kDone;
    // runs held by another runner are looked at again a few times a second, not every poll
    const auto now = std::chrono::steady_clock::now();
    if (now - last_scan < std::chrono::milliseconds(200)) return PoolNext::kWait;
    for (auto it = pending.begin(); it != pending.end();) {
      const size_t i = *it;
      if (done_by_other(i)) {
        it = pending.erase(it);
        continue;
      }
      ClaimFolder::Attempt attempt;
      if (std::optional<ClaimHolder> holder = claims.LiveHolder(runs[i].dir)) {
        attempt.holder = *holder;
      } else {
        attempt = claims.TryClaim(runs[i].dir);
      }
      if (!attempt.claim.held()) {
        const std::string who = attempt.holder.Describe();
        const std::string key = std::to_string(attempt.holder.pid) + "@" + attempt.holder.host;
        if (holders_seen.insert(key).second && !options.quiet) {
          progress.Note("another runner (" + who + ") is running " + runs[i].dir +
                        "; its runs are left to it");
        }
        ++it;
        continue;
      }
      if (attempt.took_over && !options.quiet) {
        progress.Note("taking over " + runs[i].dir + " from a runner that is gone (" +
                      attempt.stale.Describe() + ")");
      }
      // finished by another runner between the look above and the claim
      if (done_by_other(i)) {
        it = pending.erase(it);
        continue;
      }
      const fs::path run_dir = fs::path(out) / runs[i].dir;
      std::error_code error;
      fs::remove(run_dir / "run_failure.json", error);
      fs::create_directories(run_dir, error);
      if (error) throw OutputError(run_dir.string() + ": cannot create: " + error.message());
      command->argv = {exe,
                       "run",
                       runs[i].scenario_file,
                       "--seed",
                       std::to_string(runs[i].seed),
                       "--out",
                       run_dir.string(),
                       "--force"};
      for (const std::vector<std::string>* sets : {&overrides, &runs[i].overrides}) {
        for (const std::string& set : *sets) {
          command->argv.push_back("--set");
          command->argv.push_back(set);
        }
      }
      command->log_path = (run_dir / "run.log").string();
      // the child keeps the claim's lock held while it lives (also when this process is killed)
      command->inherit_fd = attempt.claim.fd();
      log_paths[i] = command->log_path;
      held[i] = std::move(attempt.claim);
      pending.erase(it);
      *id = i;
      return PoolNext::kStart;
    }
    last_scan = now;
    return pending.empty() ? PoolNext::kDone : PoolNext::kWait;
  };
  try {
    result.finished = RunDynamicPool(
        options.jobs, next, [&](size_t i) { progress.Started(runs[i].dir); },
        [&](size_t i, const ChildResult& child) {
          result.outcomes[i] =
              FinishRun(runs[i], (fs::path(out) / runs[i].dir).string(), log_paths[i], child);
          held.erase(i);  // released once the run's folder holds its outcome
          ++result.started;
          result.runs_cpu_s += child.cpu_time_s;
          progress.Finished(result.outcomes[i]);
        });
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

nlohmann::ordered_json TimingJson(const ExecuteResult& result, int jobs, double total_wall_s) {
  return {{"jobs", jobs},
          {"runs_started", result.started},
          {"runs_wall_s", result.runs_wall_s},
          {"runs_cpu_s", result.runs_cpu_s},
          {"total_wall_s", total_wall_s}};
}

}  // namespace tacsim::app
