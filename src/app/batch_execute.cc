#include "app/batch_execute.h"

#include <algorithm>
#include <chrono>
#include <filesystem>
#include <iostream>
#include <thread>

#include "app/batch_runner.h"
#include "app/exit_status.h"
#include "app/progress.h"
#include "app/run_folder.h"
#include "app/run_inputs.h"

namespace tacsim::app {
namespace fs = std::filesystem;

void PrepareBatchFolder(const std::string& out, const BatchManifest& manifest) {
  std::error_code error;
  fs::create_directories(out, error);
  if (error) throw OutputError(out + ": cannot create batch folder: " + error.message());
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

ExecuteResult ExecuteRuns(const std::vector<PlannedRun>& runs,
                          const std::vector<std::string>& overrides, const std::string& out,
                          const ExecuteOptions& options, const std::string& shard_note) {
  const std::string exe = SelfExecutable();
  ExecuteResult result;
  result.outcomes.resize(runs.size());
  // complete runs are kept (resume); the others are (re)run from scratch
  std::vector<ChildCommand> commands;
  std::vector<size_t> todo;
  for (size_t i = 0; i < runs.size(); ++i) {
    const fs::path run_dir = fs::path(out) / runs[i].dir;
    if (RunComplete(run_dir.string())) {
      result.outcomes[i] = ReadCompleteRun(run_dir.string());
      result.outcomes[i].skipped = true;
      continue;
    }
    std::error_code error;
    fs::remove(run_dir / "run_failure.json", error);
    fs::create_directories(run_dir, error);
    if (error) throw OutputError(run_dir.string() + ": cannot create: " + error.message());
    ChildCommand command;
    command.argv = {exe,
                    "run",
                    runs[i].scenario_file,
                    "--seed",
                    std::to_string(runs[i].seed),
                    "--out",
                    run_dir.string(),
                    "--force"};
    for (const std::vector<std::string>* sets : {&overrides, &runs[i].overrides}) {
      for (const std::string& set : *sets) {
        command.argv.push_back("--set");
        command.argv.push_back(set);
      }
    }
    command.log_path = (run_dir / "run.log").string();
    commands.push_back(std::move(command));
    todo.push_back(i);
  }
  result.skipped = runs.size() - todo.size();
  result.started = todo.size();
  if (!options.quiet) {
    std::cerr << options.who << ": " << runs.size() << " runs" << shard_note << " in " << out
              << ": " << result.skipped << " complete before (skipped), " << todo.size()
              << " to run with -j " << options.jobs << "\n";
  }

  const auto start = std::chrono::steady_clock::now();
  Progress progress(static_cast<int>(todo.size()), options.jobs, options.quiet, &std::cerr,
                    options.who);
  try {
    result.finished = RunPool(
        commands, options.jobs, [&](size_t k) { progress.Started(runs[todo[k]].dir); },
        [&](size_t k, const ChildResult& child) {
          const size_t i = todo[k];
          result.outcomes[i] = FinishRun(runs[i], (fs::path(out) / runs[i].dir).string(),
                                         commands[k].log_path, child);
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

nlohmann::ordered_json TimingJson(const ExecuteResult& result, int jobs, double total_wall_s) {
  return {{"jobs", jobs},
          {"runs_started", result.started},
          {"runs_wall_s", result.runs_wall_s},
          {"runs_cpu_s", result.runs_cpu_s},
          {"total_wall_s", total_wall_s}};
}

}  // namespace tacsim::app
